// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVertexNormals.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkShadingNormalsCore.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

vtkStandardNewMacro(vtkVertexNormals);

namespace
{
using vtkShadingCore::NormalWeighting;
using vtkShadingCore::Vec3;

// Cells per chunk of the topology analysis; a chunk is the unit of work of the main pass.
constexpr vtkIdType kChunkCells = 2048;
// Blocks of points own their sums; there are at most 64 of them (one mask bit each).
constexpr int kMaxBlocks = 64;
constexpr int kMinBlockShift = 12;
constexpr int kMaxPreferredShift = 16; // 64k points: a 1 MB accumulator block

enum ChunkKind : uint8_t
{
  PolyTriangles = 0, // a chunk of the polys array in which every cell is a triangle
  PolyGeneral = 1,   // a chunk of the polys array with polygons (or bad cells)
  StripTriangles = 2 // a chunk of the triangles decomposed from the strips
};

struct Chunk
{
  uint64_t Mask = 0; // bit b set: some cell of the chunk uses a point of block b
  vtkIdType Begin = 0;
  vtkIdType End = 0;
  uint8_t Kind = PolyTriangles;
  bool BadIds = false;
  bool SafeLoads = false; // no cell uses the last point: 4-float loads stay inside the array
};

struct alignas(16) Accumulator
{
  float X, Y, Z, L1;
};

// Read-only view of one vtkCellArray's raw storage.
template <typename IdT>
struct CellsView
{
  const IdT* Offsets = nullptr;
  const IdT* Conn = nullptr;
};

template <typename IdT>
CellsView<IdT> MakeView(vtkCellArray* ca)
{
  CellsView<IdT> v;
  if (sizeof(IdT) == 8)
  {
    v.Offsets = reinterpret_cast<const IdT*>(ca->GetOffsetsArray64()->GetPointer(0));
    v.Conn = reinterpret_cast<const IdT*>(ca->GetConnectivityArray64()->GetPointer(0));
  }
  else
  {
    v.Offsets = reinterpret_cast<const IdT*>(ca->GetOffsetsArray32()->GetPointer(0));
    v.Conn = reinterpret_cast<const IdT*>(ca->GetConnectivityArray32()->GetPointer(0));
  }
  return v;
}

inline bool InBlock(vtkIdType id, vtkIdType b0, vtkIdType bn)
{
  return static_cast<uint64_t>(id - b0) < static_cast<uint64_t>(bn);
}

inline void Add(Accumulator& a, const vtkShadingCore::Corner& c)
{
  a.X += c.x;
  a.Y += c.y;
  a.Z += c.z;
  a.L1 += c.l1;
}

// Computes the analysis of polys chunks: masks, triangle-only flags and id validity.
template <typename IdT>
struct AnalyzeChunks
{
  CellsView<IdT> Cells;
  std::vector<Chunk>* Chunks;
  vtkIdType NumPoints;
  int Shift;

  void operator()(vtkIdType first, vtkIdType last)
  {
    for (vtkIdType k = first; k < last; ++k)
    {
      Chunk& ch = (*this->Chunks)[k];
      const IdT* off = this->Cells.Offsets;
      const vtkIdType c0 = ch.Begin, c1 = ch.End;
      bool allTri =
        (static_cast<vtkIdType>(off[c1]) - static_cast<vtkIdType>(off[c0])) == 3 * (c1 - c0);
      if (allTri)
      {
        for (vtkIdType c = c0; c < c1; ++c)
        {
          allTri &= (off[c + 1] - off[c]) == 3;
        }
      }
      const IdT* conn = this->Cells.Conn;
      const vtkIdType e0 = off[c0], e1 = off[c1];
      uint64_t mask = 0, maxId = 0;
      const uint64_t n = static_cast<uint64_t>(this->NumPoints);
      for (vtkIdType e = e0; e < e1; ++e)
      {
        // Negative ids become huge unsigned values and fail the range test too.
        const uint64_t id = static_cast<uint64_t>(static_cast<vtkIdType>(conn[e]));
        maxId = id > maxId ? id : maxId;
        mask |= uint64_t(1) << ((id >> this->Shift) & 63);
      }
      ch.Mask = mask;
      ch.BadIds = maxId >= n;
      ch.SafeLoads = maxId + 1 < n;
      ch.Kind = allTri ? PolyTriangles : PolyGeneral;
    }
  }
};

// The per-block work: accumulate every contribution to points of the block, in cell order.
template <NormalWeighting W, typename PT, typename IdT>
struct BlockWorker
{
  const PT* Pts;
  vtkIdType LastPoint;
  bool PoorLocality;
  CellsView<IdT> Polys;
  const vtkIdType* StripTris;
  const std::vector<Chunk>* Chunks;
  const std::vector<std::vector<int>>* BlockChunks;
  const std::vector<vtkIdType>* BlockStart;
  float Scale;
  float Fallback[3];
  float* Normals;
  vtkSMPThreadLocal<std::vector<Accumulator>> Scratch;
  vtkSMPThreadLocal<vtkIdType> Fallbacks;
  vtkSMPThreadLocal<vtkIdType> Degenerate;

  Vec3<PT> P(vtkIdType i) const
  {
    const PT* p = this->Pts + 3 * i;
    return { p[0], p[1], p[2] };
  }

#if VTKSHADING_CORE_SSE2
  // Four floats from point i (lane 3 belongs to the next point, or is 0 for the last point).
  __m128 Load(vtkIdType i) const
  {
    const float* p = reinterpret_cast<const float*>(this->Pts) + 3 * i;
    return i < this->LastPoint ? _mm_loadu_ps(p) : _mm_set_ps(0.0f, p[2], p[1], p[0]);
  }

  // Prefetch distance (triangles) when point ids jump around memory (poor locality).
  static constexpr vtkIdType kPrefetch = 12;

  template <bool Prefetch, typename TIdT>
  void TrianglesSSE(const TIdT* conn, vtkIdType c0, vtkIdType c1, vtkIdType b0, vtkIdType bn,
    Accumulator* acc, vtkIdType& degenerate, bool safeLoads) const
  {
    __m128 c[3];
    float* a = reinterpret_cast<float*>(acc);
    const float* pts = reinterpret_cast<const float*>(this->Pts);
    for (vtkIdType t = c0; t < c1; ++t)
    {
      const TIdT* tri = conn + 3 * t;
      if (Prefetch && t + kPrefetch < c1)
      {
        // Random point ids: fetch the points and accumulators of a later triangle now, so the
        // cache misses overlap instead of queueing (prefetches of foreign addresses are harmless).
        const TIdT* far = tri + 3 * kPrefetch;
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType id = far[k];
          _mm_prefetch(reinterpret_cast<const char*>(pts + 3 * id), _MM_HINT_T0);
          if (InBlock(id, b0, bn))
          {
            _mm_prefetch(reinterpret_cast<const char*>(a + 4 * (id - b0)), _MM_HINT_T0);
          }
        }
      }
      const vtkIdType i0 = tri[0], i1 = tri[1], i2 = tri[2];
      const bool in0 = InBlock(i0, b0, bn);
      const bool in1 = InBlock(i1, b0, bn);
      const bool in2 = InBlock(i2, b0, bn);
      if (!(in0 | in1 | in2))
      {
        continue;
      }
      const __m128 p0 = safeLoads ? _mm_loadu_ps(pts + 3 * i0) : this->Load(i0);
      const __m128 p1 = safeLoads ? _mm_loadu_ps(pts + 3 * i1) : this->Load(i1);
      const __m128 p2 = safeLoads ? _mm_loadu_ps(pts + 3 * i2) : this->Load(i2);
      if (!vtkShadingCore::sse::TriangleCorners<W>(p0, p1, p2, this->Scale, c))
      {
        degenerate += in0 ? 1 : 0;
        continue;
      }
      // Corners outside the block go to the sink slot at index bn (never read): no branches.
      float* q0 = a + 4 * (in0 ? i0 - b0 : bn);
      float* q1 = a + 4 * (in1 ? i1 - b0 : bn);
      float* q2 = a + 4 * (in2 ? i2 - b0 : bn);
      _mm_store_ps(q0, _mm_add_ps(_mm_load_ps(q0), c[0]));
      _mm_store_ps(q1, _mm_add_ps(_mm_load_ps(q1), c[1]));
      _mm_store_ps(q2, _mm_add_ps(_mm_load_ps(q2), c[2]));
    }
  }
#endif

  template <typename TIdT>
  void Triangles(const TIdT* conn, vtkIdType c0, vtkIdType c1, vtkIdType b0, vtkIdType bn,
    Accumulator* acc, vtkIdType& degenerate, bool safeLoads = false) const
  {
    (void)safeLoads;
#if VTKSHADING_CORE_SSE2
    if (std::is_same<PT, float>::value)
    {
      if (this->PoorLocality)
      {
        this->TrianglesSSE<true>(conn, c0, c1, b0, bn, acc, degenerate, safeLoads);
      }
      else
      {
        this->TrianglesSSE<false>(conn, c0, c1, b0, bn, acc, degenerate, safeLoads);
      }
      return;
    }
#endif
    vtkShadingCore::Corner c[3];
    for (vtkIdType t = c0; t < c1; ++t)
    {
      const TIdT* tri = conn + 3 * t;
      const vtkIdType i0 = tri[0], i1 = tri[1], i2 = tri[2];
      const bool in0 = InBlock(i0, b0, bn);
      const bool in1 = InBlock(i1, b0, bn);
      const bool in2 = InBlock(i2, b0, bn);
      if (!(in0 | in1 | in2))
      {
        continue;
      }
      if (!vtkShadingCore::TriangleCorners<W>(
            this->P(i0), this->P(i1), this->P(i2), this->Scale, c))
      {
        degenerate += in0 ? 1 : 0;
        continue;
      }
      if (in0)
      {
        Add(acc[i0 - b0], c[0]);
      }
      if (in1)
      {
        Add(acc[i1 - b0], c[1]);
      }
      if (in2)
      {
        Add(acc[i2 - b0], c[2]);
      }
    }
  }

  void Polygons(vtkIdType c0, vtkIdType c1, vtkIdType b0, vtkIdType bn, Accumulator* acc,
    vtkIdType& degenerate) const
  {
    const IdT* off = this->Polys.Offsets;
    const IdT* conn = this->Polys.Conn;
    for (vtkIdType c = c0; c < c1; ++c)
    {
      const IdT* ids = conn + off[c];
      const int n = static_cast<int>(off[c + 1] - off[c]);
      bool any = false;
      for (int i = 0; i < n; ++i)
      {
        any |= InBlock(ids[i], b0, bn);
      }
      if (!any)
      {
        continue;
      }
      if (n < 3)
      {
        degenerate += InBlock(n > 0 ? ids[0] : -1, b0, bn) ? 1 : 0;
        continue;
      }
      if (n == 3)
      {
        this->Triangles(ids, 0, 1, b0, bn, acc, degenerate);
        continue;
      }
      const Vec3<PT> origin = this->P(ids[0]);
      auto rel = [&](int i)
      { return vtkShadingCore::Cast<double>(vtkShadingCore::Sub(this->P(ids[i]), origin)); };
      auto emit = [&](int i, const Vec3<float>& v)
      {
        if (InBlock(ids[i], b0, bn))
        {
          Add(acc[ids[i] - b0], vtkShadingCore::MakeCorner(v));
        }
      };
      if (!vtkShadingCore::PolygonCorners<W>(n, rel, this->Scale, emit))
      {
        degenerate += InBlock(ids[0], b0, bn) ? 1 : 0;
      }
    }
  }

  void Initialize()
  {
    this->Fallbacks.Local() = 0;
    this->Degenerate.Local() = 0;
  }

  void operator()(vtkIdType firstBlock, vtkIdType lastBlock)
  {
    std::vector<Accumulator>& scratch = this->Scratch.Local();
    vtkIdType& fallbacks = this->Fallbacks.Local();
    vtkIdType& degenerate = this->Degenerate.Local();
    for (vtkIdType b = firstBlock; b < lastBlock; ++b)
    {
      const vtkIdType b0 = (*this->BlockStart)[b];
      const vtkIdType bn = (*this->BlockStart)[b + 1] - b0;
      if (static_cast<vtkIdType>(scratch.size()) < bn + 1)
      {
        scratch.resize(bn + 1); // + the sink slot
      }
      Accumulator* acc = scratch.data();
      std::fill(acc, acc + bn, Accumulator{ 0.f, 0.f, 0.f, 0.f });
      for (int k : (*this->BlockChunks)[b])
      {
        const Chunk& ch = (*this->Chunks)[k];
        switch (ch.Kind)
        {
          case PolyTriangles:
            this->Triangles(
              this->Polys.Conn, ch.Begin, ch.End, b0, bn, acc, degenerate, ch.SafeLoads);
            break;
          case PolyGeneral:
            this->Polygons(ch.Begin, ch.End, b0, bn, acc, degenerate);
            break;
          default:
            this->Triangles(
              this->StripTris, ch.Begin, ch.End, b0, bn, acc, degenerate, ch.SafeLoads);
            break;
        }
      }
      float* out = this->Normals + 3 * b0;
      vtkIdType i = 0;
#if VTKSHADING_CORE_SSE2
      for (; i + 4 <= bn; i += 4)
      {
        fallbacks += vtkShadingCore::sse::FinalizeNormals4(
          reinterpret_cast<const float*>(acc + i), this->Fallback, out + 3 * i);
      }
#endif
      for (; i < bn; ++i)
      {
        const float sum[3] = { acc[i].X, acc[i].Y, acc[i].Z };
        if (!vtkShadingCore::FinalizeNormal(sum, acc[i].L1, this->Fallback, out + 3 * i))
        {
          ++fallbacks;
        }
      }
    }
  }

  void Reduce() {}
};

// Finite check and bounds of the points in one parallel pass.
template <typename PT>
struct PointScan
{
  const PT* Pts;
  vtkSMPThreadLocal<std::array<double, 6>> Bounds;
  vtkSMPThreadLocal<vtkIdType> NonFinite;

  void Initialize()
  {
    const double inf = std::numeric_limits<double>::infinity();
    this->Bounds.Local() = { inf, -inf, inf, -inf, inf, -inf };
    this->NonFinite.Local() = 0;
  }
  void operator()(vtkIdType first, vtkIdType last)
  {
#if VTKSHADING_CORE_SSE2
    if (std::is_same<PT, float>::value)
    {
      this->ScanSSE(reinterpret_cast<const float*>(this->Pts), first, last);
      return;
    }
#endif
    std::array<double, 6>& b = this->Bounds.Local();
    PT lo[3] = { static_cast<PT>(b[0]), static_cast<PT>(b[2]), static_cast<PT>(b[4]) };
    PT hi[3] = { static_cast<PT>(b[1]), static_cast<PT>(b[3]), static_cast<PT>(b[5]) };
    vtkIdType bad = 0;
    for (vtkIdType i = first; i < last; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        const PT v = this->Pts[3 * i + k];
        bad += std::isfinite(v) ? 0 : 1;
        lo[k] = v < lo[k] ? v : lo[k];
        hi[k] = v > hi[k] ? v : hi[k];
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      b[2 * k] = lo[k];
      b[2 * k + 1] = hi[k];
    }
    this->NonFinite.Local() += bad;
  }
#if VTKSHADING_CORE_SSE2
  // Four points (12 floats) at a time: lanes hold (x y z x)(y z x y)(z x y z).
  void ScanSSE(const float* pts, vtkIdType first, vtkIdType last)
  {
    std::array<double, 6>& b = this->Bounds.Local();
    const float inf = std::numeric_limits<float>::infinity();
    __m128 lo[3], hi[3], bad = _mm_setzero_ps();
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = _mm_set1_ps(inf);
      hi[k] = _mm_set1_ps(-inf);
    }
    vtkIdType i = first;
    for (; i + 4 <= last; i += 4)
    {
      for (int k = 0; k < 3; ++k)
      {
        const __m128 v = _mm_loadu_ps(pts + 3 * i + 4 * k);
        // v - v is 0 for finite values and NaN for NaN or Inf.
        bad = _mm_or_ps(bad, _mm_cmpunord_ps(_mm_sub_ps(v, v), _mm_sub_ps(v, v)));
        lo[k] = _mm_min_ps(lo[k], v);
        hi[k] = _mm_max_ps(hi[k], v);
      }
    }
    alignas(16) float l[3][4], h[3][4];
    for (int k = 0; k < 3; ++k)
    {
      _mm_store_ps(l[k], lo[k]);
      _mm_store_ps(h[k], hi[k]);
    }
    vtkIdType nonFinite = _mm_movemask_ps(bad) ? 1 : 0;
    for (int lane = 0; lane < 12; ++lane)
    {
      const int comp = lane % 3;
      b[2 * comp] = std::min(b[2 * comp], static_cast<double>(l[lane / 4][lane % 4]));
      b[2 * comp + 1] = std::max(b[2 * comp + 1], static_cast<double>(h[lane / 4][lane % 4]));
    }
    for (; i < last; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        const float v = pts[3 * i + k];
        nonFinite += std::isfinite(v) ? 0 : 1;
        b[2 * k] = std::min(b[2 * k], static_cast<double>(v));
        b[2 * k + 1] = std::max(b[2 * k + 1], static_cast<double>(v));
      }
    }
    this->NonFinite.Local() += nonFinite;
  }
#endif
  void Reduce() {}
};

// Unit normals of every cell (verts and lines get zero), computed in double.
template <typename PT>
struct CellNormalsWorker
{
  const PT* Pts;
  vtkPolyData* Mesh;
  vtkIdType NumVertsLines;
  vtkIdType NumPolys;
  const float* Fallback;
  float* Out;
  vtkSMPThreadLocal<vtkSmartPointer<vtkIdList>> Ids;

  Vec3<double> Rel(vtkIdType i, vtkIdType o) const
  {
    const PT* p = this->Pts + 3 * i;
    const PT* q = this->Pts + 3 * o;
    return { static_cast<double>(p[0] - q[0]), static_cast<double>(p[1] - q[1]),
      static_cast<double>(p[2] - q[2]) };
  }

  void Initialize() { this->Ids.Local() = vtkSmartPointer<vtkIdList>::New(); }

  void operator()(vtkIdType first, vtkIdType last)
  {
    vtkIdList* ids = this->Ids.Local();
    vtkCellArray* polys = this->Mesh->GetPolys();
    vtkCellArray* strips = this->Mesh->GetStrips();
    for (vtkIdType c = first; c < last; ++c)
    {
      float* out = this->Out + 3 * (c + this->NumVertsLines);
      Vec3<double> n{ 0.0, 0.0, 0.0 };
      double ext2 = 0.0;
      if (c < this->NumPolys)
      {
        polys->GetCellAtId(c, ids);
        const vtkIdType np = ids->GetNumberOfIds();
        if (np >= 3)
        {
          const vtkIdType* p = ids->GetPointer(0);
          n = vtkShadingCore::NewellNormal(
            static_cast<int>(np), [&](int i) { return this->Rel(p[i], p[0]); });
          for (vtkIdType i = 1; i < np; ++i)
          {
            const Vec3<double> r = this->Rel(p[i], p[0]);
            ext2 = std::max(ext2, vtkShadingCore::Dot(r, r));
          }
        }
      }
      else
      {
        strips->GetCellAtId(c - this->NumPolys, ids);
        const vtkIdType np = ids->GetNumberOfIds();
        const vtkIdType* p = ids->GetPointer(0);
        for (vtkIdType i = 0; i + 2 < np; ++i)
        {
          const vtkIdType a = p[i], b = (i & 1) ? p[i + 2] : p[i + 1],
                          d = (i & 1) ? p[i + 1] : p[i + 2];
          const Vec3<double> e1 = this->Rel(b, a), e2 = this->Rel(d, a);
          const Vec3<double> x = vtkShadingCore::Cross(e1, e2);
          n = { n.x + x.x, n.y + x.y, n.z + x.z };
          ext2 = std::max(ext2, std::max(vtkShadingCore::Dot(e1, e1), vtkShadingCore::Dot(e2, e2)));
        }
      }
      const double len = std::sqrt(vtkShadingCore::Dot(n, n));
      if (len > vtkShadingCore::kDegenerate * ext2 && std::isfinite(len))
      {
        out[0] = static_cast<float>(n.x / len);
        out[1] = static_cast<float>(n.y / len);
        out[2] = static_cast<float>(n.z / len);
      }
      else
      {
        out[0] = this->Fallback[0];
        out[1] = this->Fallback[1];
        out[2] = this->Fallback[2];
      }
    }
  }
  void Reduce() {}
};

} // namespace

struct vtkVertexNormals::Internals
{
  // Topology cache: valid while these cell arrays and the number of points are unchanged.
  vtkCellArray* Polys = nullptr;
  vtkMTimeType PolysTime = 0;
  vtkCellArray* Strips = nullptr;
  vtkMTimeType StripsTime = 0;
  vtkIdType NumPoints = -1;
  bool Valid = false;

  std::vector<Chunk> Chunks;
  std::vector<vtkIdType> StripTris; // triangles of the strips, 3 ids each, winding corrected
  std::vector<std::vector<int>> BlockChunks;
  std::vector<vtkIdType> BlockStart;
  bool GoodLocality = true;
};

//------------------------------------------------------------------------------
vtkVertexNormals::vtkVertexNormals()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkVertexNormals::~vtkVertexNormals() = default;

//------------------------------------------------------------------------------
const char* vtkVertexNormals::GetWeightingAsString(int weighting)
{
  switch (weighting)
  {
    case UNIFORM:
      return "Uniform";
    case AREA:
      return "Area";
    case ANGLE:
      return "Angle";
    case MAX:
      return "Max";
    default:
      return "Unknown";
  }
}

//------------------------------------------------------------------------------
const char* vtkVertexNormals::GetWeightingAsString()
{
  return vtkVertexNormals::GetWeightingAsString(this->Weighting);
}

//------------------------------------------------------------------------------
void vtkVertexNormals::SetFallbackNormal(double x, double y, double z)
{
  const double len = std::sqrt(x * x + y * y + z * z);
  if (!std::isfinite(len) || !(len > 0.0))
  {
    vtkErrorMacro(<< "SetFallbackNormal: (" << x << ", " << y << ", " << z
                  << ") is not a usable direction; keeping (" << this->FallbackNormal[0] << ", "
                  << this->FallbackNormal[1] << ", " << this->FallbackNormal[2] << ").");
    return;
  }
  const double n[3] = { x / len, y / len, z / len };
  if (n[0] != this->FallbackNormal[0] || n[1] != this->FallbackNormal[1] ||
    n[2] != this->FallbackNormal[2])
  {
    std::copy(n, n + 3, this->FallbackNormal);
    this->Modified();
  }
}

namespace
{
template <NormalWeighting W, typename PT, typename IdT>
void RunBlocks(vtkVertexNormals* self, const PT* pts, vtkCellArray* polys,
  const std::vector<vtkIdType>& stripTris, const std::vector<Chunk>& chunks,
  const std::vector<std::vector<int>>& blockChunks, const std::vector<vtkIdType>& blockStart,
  bool poorLocality, float scale, const float fallback[3], float* normals, vtkIdType& fallbacks,
  vtkIdType& degenerate)
{
  BlockWorker<W, PT, IdT> worker;
  worker.Pts = pts;
  worker.LastPoint = static_cast<vtkIdType>(blockStart.back()) - 1;
  worker.PoorLocality = poorLocality;
  if (polys && polys->GetNumberOfCells() > 0)
  {
    worker.Polys = MakeView<IdT>(polys);
  }
  worker.StripTris = stripTris.data();
  worker.Chunks = &chunks;
  worker.BlockChunks = &blockChunks;
  worker.BlockStart = &blockStart;
  worker.Scale = scale;
  std::copy(fallback, fallback + 3, worker.Fallback);
  worker.Normals = normals;
  const vtkIdType nBlocks = static_cast<vtkIdType>(blockChunks.size());
  // A few waves so progress can be reported from the calling thread.
  const vtkIdType waves = nBlocks >= 8 ? 4 : 1;
  for (vtkIdType w = 0; w < waves; ++w)
  {
    const vtkIdType b0 = nBlocks * w / waves, b1 = nBlocks * (w + 1) / waves;
    vtkSMPTools::For(b0, b1, 1, worker);
    self->UpdateProgress(0.3 + 0.6 * static_cast<double>(w + 1) / static_cast<double>(waves));
  }
  fallbacks = 0;
  degenerate = 0;
  for (vtkIdType v : worker.Fallbacks)
  {
    fallbacks += v;
  }
  for (vtkIdType v : worker.Degenerate)
  {
    degenerate += v;
  }
}

template <typename PT, typename IdT>
void DispatchWeighting(int weighting, vtkVertexNormals* self, const PT* pts, vtkCellArray* polys,
  const std::vector<vtkIdType>& stripTris, const std::vector<Chunk>& chunks,
  const std::vector<std::vector<int>>& blockChunks, const std::vector<vtkIdType>& blockStart,
  bool poorLocality, float scale, const float fallback[3], float* normals, vtkIdType& fallbacks,
  vtkIdType& degenerate)
{
  switch (weighting)
  {
    case vtkVertexNormals::UNIFORM:
      RunBlocks<NormalWeighting::Uniform, PT, IdT>(self, pts, polys, stripTris, chunks, blockChunks,
        blockStart, poorLocality, scale, fallback, normals, fallbacks, degenerate);
      break;
    case vtkVertexNormals::ANGLE:
      RunBlocks<NormalWeighting::Angle, PT, IdT>(self, pts, polys, stripTris, chunks, blockChunks,
        blockStart, poorLocality, scale, fallback, normals, fallbacks, degenerate);
      break;
    case vtkVertexNormals::MAX:
      RunBlocks<NormalWeighting::Max, PT, IdT>(self, pts, polys, stripTris, chunks, blockChunks,
        blockStart, poorLocality, scale, fallback, normals, fallbacks, degenerate);
      break;
    default:
      RunBlocks<NormalWeighting::Area, PT, IdT>(self, pts, polys, stripTris, chunks, blockChunks,
        blockStart, poorLocality, scale, fallback, normals, fallbacks, degenerate);
      break;
  }
}
} // namespace

//------------------------------------------------------------------------------
int vtkVertexNormals::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfFallbackNormals = 0;
  this->NumberOfDegenerateCells = 0;
  if (!input || !output)
  {
    vtkErrorMacro(<< "Missing input or output poly data.");
    return 0;
  }
  output->Initialize();

  const vtkIdType numPts = input->GetNumberOfPoints();
  if (numPts <= 0 || !input->GetPoints())
  {
    vtkErrorMacro(<< "Input has no points: nothing to compute normals for.");
    return 1;
  }
  vtkCellArray* polys = input->GetPolys();
  vtkCellArray* strips = input->GetStrips();
  const vtkIdType numPolys = polys ? polys->GetNumberOfCells() : 0;
  const vtkIdType numStrips = strips ? strips->GetNumberOfCells() : 0;
  if (numPolys + numStrips == 0)
  {
    vtkErrorMacro(<< "Input has no polygons or triangle strips: vertex normals need faces.");
    return 1;
  }
  const vtkIdType numVertsLines = input->GetNumberOfVerts() + input->GetNumberOfLines();
  if (numVertsLines > 0 && !this->WarnedAboutVertsAndLines)
  {
    vtkWarningMacro(<< "Input has " << numVertsLines
                    << " vertex/line cells; they are passed through and ignored for normals.");
    this->WarnedAboutVertsAndLines = true;
  }

  // Points as a contiguous float or double array (other types are converted to double).
  vtkDataArray* ptData = input->GetPoints()->GetData();
  vtkSmartPointer<vtkDataArray> ptsHold = ptData;
  const bool isFloat = vtkFloatArray::FastDownCast(ptData) != nullptr;
  const bool isDouble = vtkDoubleArray::FastDownCast(ptData) != nullptr;
  if ((!isFloat && !isDouble) || ptData->GetNumberOfComponents() != 3)
  {
    vtkNew<vtkDoubleArray> converted;
    converted->DeepCopy(ptData);
    ptsHold = converted;
  }
  const bool useFloat = vtkFloatArray::FastDownCast(ptsHold) != nullptr;
  const void* rawPts = ptsHold->GetVoidPointer(0);

  // Pass 1: finite check and bounds.
  double bounds[6];
  vtkIdType nonFinite = 0;
  auto scanPoints = [&](auto* pts)
  {
    using PT = std::remove_const_t<std::remove_pointer_t<decltype(pts)>>;
    PointScan<PT> scan;
    scan.Pts = pts;
    vtkSMPTools::For(0, numPts, 65536, scan);
    bounds[0] = bounds[2] = bounds[4] = std::numeric_limits<double>::infinity();
    bounds[1] = bounds[3] = bounds[5] = -std::numeric_limits<double>::infinity();
    for (const auto& b : scan.Bounds)
    {
      for (int k = 0; k < 3; ++k)
      {
        bounds[2 * k] = std::min(bounds[2 * k], b[2 * k]);
        bounds[2 * k + 1] = std::max(bounds[2 * k + 1], b[2 * k + 1]);
      }
    }
    for (vtkIdType v : scan.NonFinite)
    {
      nonFinite += v;
    }
  };
  if (useFloat)
  {
    scanPoints(static_cast<const float*>(rawPts));
  }
  else
  {
    scanPoints(static_cast<const double*>(rawPts));
  }
  if (nonFinite > 0)
  {
    vtkErrorMacro(<< "Input has non-finite (NaN or Inf) point coordinates; no normals computed.");
    return 1;
  }
  this->UpdateProgress(0.1);

  // Pass 2: topology analysis (cached while the cells are unchanged).
  Internals& in = *this->Internal;
  // Blocks: about 16 of them (load balance with few scanned overlaps), 4k to 64k points each,
  // and never more than 64.
  int shift = kMinBlockShift;
  while (shift < kMaxPreferredShift && (numPts >> (shift + 1)) >= 16)
  {
    ++shift;
  }
  while ((numPts >> shift) >= kMaxBlocks)
  {
    ++shift;
  }
  const bool cacheHit = in.Valid && in.Polys == polys && in.Strips == strips &&
    in.NumPoints == numPts && (!polys || in.PolysTime == polys->GetMTime()) &&
    (!strips || in.StripsTime == strips->GetMTime());
  if (!cacheHit)
  {
    in.Valid = false;
    in.Chunks.clear();
    in.StripTris.clear();
    for (vtkIdType c = 0; c < numPolys; c += kChunkCells)
    {
      Chunk ch;
      ch.Begin = c;
      ch.End = std::min(numPolys, c + kChunkCells);
      in.Chunks.push_back(ch);
    }
    const vtkIdType numPolyChunks = static_cast<vtkIdType>(in.Chunks.size());
    if (numPolys > 0)
    {
      if (polys->IsStorage64Bit())
      {
        AnalyzeChunks<vtkTypeInt64> an{ MakeView<vtkTypeInt64>(polys), &in.Chunks, numPts, shift };
        vtkSMPTools::For(0, numPolyChunks, 16, an);
      }
      else
      {
        AnalyzeChunks<vtkTypeInt32> an{ MakeView<vtkTypeInt32>(polys), &in.Chunks, numPts, shift };
        vtkSMPTools::For(0, numPolyChunks, 16, an);
      }
    }
    bool badIds = false;
    for (const Chunk& ch : in.Chunks)
    {
      badIds |= ch.BadIds;
    }
    // Strips become triangles (odd triangles flipped so all keep the strip's orientation).
    if (numStrips > 0)
    {
      vtkNew<vtkIdList> ids;
      for (vtkIdType s = 0; s < numStrips && !badIds; ++s)
      {
        strips->GetCellAtId(s, ids);
        const vtkIdType np = ids->GetNumberOfIds();
        for (vtkIdType i = 0; i < np; ++i)
        {
          badIds |= ids->GetId(i) < 0 || ids->GetId(i) >= numPts;
        }
        for (vtkIdType i = 0; i + 2 < np && !badIds; ++i)
        {
          const vtkIdType a = ids->GetId(i);
          const vtkIdType b = ids->GetId((i & 1) ? i + 2 : i + 1);
          const vtkIdType d = ids->GetId((i & 1) ? i + 1 : i + 2);
          in.StripTris.insert(in.StripTris.end(), { a, b, d });
        }
      }
      const vtkIdType numStripTris = static_cast<vtkIdType>(in.StripTris.size() / 3);
      for (vtkIdType t = 0; t < numStripTris && !badIds; t += kChunkCells)
      {
        Chunk ch;
        ch.Begin = t;
        ch.End = std::min(numStripTris, t + kChunkCells);
        ch.Kind = StripTriangles;
        vtkIdType maxId = 0;
        for (vtkIdType e = 3 * ch.Begin; e < 3 * ch.End; ++e)
        {
          ch.Mask |= uint64_t(1) << ((in.StripTris[e] >> shift) & 63);
          maxId = std::max(maxId, in.StripTris[e]);
        }
        ch.SafeLoads = maxId + 1 < numPts;
        in.Chunks.push_back(ch);
      }
    }
    if (badIds)
    {
      in.Chunks.clear();
      in.StripTris.clear();
      vtkErrorMacro(<< "Input cells reference point ids outside [0, " << numPts
                    << "); no normals computed.");
      return 1;
    }

    // Blocks: fixed power-of-two ranges when the mesh has locality; otherwise one contiguous
    // range per thread, each scanning every chunk. Either way each point's sum is accumulated in
    // cell order, so the result does not depend on the partition.
    const int nBlocks = static_cast<int>((numPts + (vtkIdType(1) << shift) - 1) >> shift);
    vtkIdType scanned = 0, total = 0;
    for (const Chunk& ch : in.Chunks)
    {
      const vtkIdType cells = ch.End - ch.Begin;
      scanned += cells * static_cast<vtkIdType>(__builtin_popcountll(ch.Mask));
      total += cells;
    }
    in.GoodLocality = scanned <= 2 * total || nBlocks <= 2;
    in.BlockChunks.clear();
    in.BlockStart.clear();
    if (in.GoodLocality)
    {
      in.BlockChunks.resize(nBlocks);
      for (int b = 0; b <= nBlocks; ++b)
      {
        in.BlockStart.push_back(std::min(numPts, vtkIdType(b) << shift));
      }
      for (int k = 0; k < static_cast<int>(in.Chunks.size()); ++k)
      {
        for (int b = 0; b < nBlocks; ++b)
        {
          if (in.Chunks[k].Mask & (uint64_t(1) << b))
          {
            in.BlockChunks[b].push_back(k);
          }
        }
      }
    }
    else
    {
      const int p = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
      std::vector<int> all(in.Chunks.size());
      for (int k = 0; k < static_cast<int>(all.size()); ++k)
      {
        all[k] = k;
      }
      in.BlockChunks.assign(p, all);
      for (int b = 0; b <= p; ++b)
      {
        in.BlockStart.push_back(numPts * b / p);
      }
    }
    in.Polys = polys;
    in.PolysTime = polys ? polys->GetMTime() : 0;
    in.Strips = strips;
    in.StripsTime = strips ? strips->GetMTime() : 0;
    in.NumPoints = numPts;
    in.Valid = true;
    ++this->NumberOfTopologyBuilds;
  }
  else if (!in.GoodLocality &&
    static_cast<int>(in.BlockChunks.size()) != vtkSMPTools::GetEstimatedNumberOfThreads())
  {
    // Poor locality: re-split per thread count (results do not depend on it).
    const int p = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
    std::vector<int> all = in.BlockChunks[0];
    in.BlockChunks.assign(p, all);
    in.BlockStart.clear();
    for (int b = 0; b <= p; ++b)
    {
      in.BlockStart.push_back(numPts * b / p);
    }
  }
  this->UpdateProgress(0.3);

  // Pass 3: per-block accumulation and normalisation.
  const double dx = bounds[1] - bounds[0], dy = bounds[3] - bounds[2], dz = bounds[5] - bounds[4];
  double diag = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(diag > 0.0) || !std::isfinite(diag))
  {
    diag = 1.0;
  }
  float scale = 1.0f;
  if (this->Weighting == AREA)
  {
    scale = static_cast<float>(1.0 / (diag * diag));
  }
  else if (this->Weighting == MAX)
  {
    scale = static_cast<float>(diag * diag);
  }
  if (!std::isfinite(scale) || !(scale > 0.0f))
  {
    scale = 1.0f;
  }
  const float fallback[3] = { static_cast<float>(this->FallbackNormal[0]),
    static_cast<float>(this->FallbackNormal[1]), static_cast<float>(this->FallbackNormal[2]) };

  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(numPts);
  float* nptr = normals->GetPointer(0);
  vtkIdType fallbacks = 0, degenerate = 0;
  const bool ids64 = numPolys == 0 || polys->IsStorage64Bit();
  if (useFloat && ids64)
  {
    DispatchWeighting<float, vtkTypeInt64>(this->Weighting, this, static_cast<const float*>(rawPts),
      polys, in.StripTris, in.Chunks, in.BlockChunks, in.BlockStart, !in.GoodLocality, scale,
      fallback, nptr, fallbacks, degenerate);
  }
  else if (useFloat)
  {
    DispatchWeighting<float, vtkTypeInt32>(this->Weighting, this, static_cast<const float*>(rawPts),
      polys, in.StripTris, in.Chunks, in.BlockChunks, in.BlockStart, !in.GoodLocality, scale,
      fallback, nptr, fallbacks, degenerate);
  }
  else if (ids64)
  {
    DispatchWeighting<double, vtkTypeInt64>(this->Weighting, this,
      static_cast<const double*>(rawPts), polys, in.StripTris, in.Chunks, in.BlockChunks,
      in.BlockStart, !in.GoodLocality, scale, fallback, nptr, fallbacks, degenerate);
  }
  else
  {
    DispatchWeighting<double, vtkTypeInt32>(this->Weighting, this,
      static_cast<const double*>(rawPts), polys, in.StripTris, in.Chunks, in.BlockChunks,
      in.BlockStart, !in.GoodLocality, scale, fallback, nptr, fallbacks, degenerate);
  }
  this->NumberOfFallbackNormals = fallbacks;
  this->NumberOfDegenerateCells = degenerate;

  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetPointData()->SetNormals(normals);

  if (this->ComputeCellNormals)
  {
    const vtkIdType numCells = input->GetNumberOfCells();
    vtkNew<vtkFloatArray> cellNormals;
    cellNormals->SetName("Normals");
    cellNormals->SetNumberOfComponents(3);
    cellNormals->SetNumberOfTuples(numCells);
    float* cptr = cellNormals->GetPointer(0);
    std::fill(cptr, cptr + 3 * numVertsLines, 0.0f);
    auto cellPass = [&](auto* pts)
    {
      using PT = std::remove_const_t<std::remove_pointer_t<decltype(pts)>>;
      CellNormalsWorker<PT> w;
      w.Pts = pts;
      w.Mesh = input;
      w.NumVertsLines = numVertsLines;
      w.NumPolys = numPolys;
      w.Fallback = fallback;
      w.Out = cptr;
      vtkSMPTools::For(0, numPolys + numStrips, 4096, w);
    };
    if (useFloat)
    {
      cellPass(static_cast<const float*>(rawPts));
    }
    else
    {
      cellPass(static_cast<const double*>(rawPts));
    }
    output->GetCellData()->SetNormals(cellNormals);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkVertexNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Weighting: " << this->GetWeightingAsString() << "\n";
  os << indent << "ComputeCellNormals: " << (this->ComputeCellNormals ? "On" : "Off") << "\n";
  os << indent << "FallbackNormal: (" << this->FallbackNormal[0] << ", " << this->FallbackNormal[1]
     << ", " << this->FallbackNormal[2] << ")\n";
  os << indent << "NumberOfFallbackNormals: " << this->NumberOfFallbackNormals << "\n";
  os << indent << "NumberOfDegenerateCells: " << this->NumberOfDegenerateCells << "\n";
  os << indent << "NumberOfTopologyBuilds: " << this->NumberOfTopologyBuilds << "\n";
}
