// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVertexNormalsAccumulate.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkShadingNormalsCore.h"
#include "vtkVertexNormals.h"
#include "vtkVertexNormalsPoints.h"
#include "vtkVertexNormalsSMP.h"
#include "vtkVertexNormalsTopology.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <vector>

namespace
{
using namespace vtkVertexNormalsPrivate;
using vtkShadingCore::NormalWeighting;
using vtkShadingCore::Vec3;

// The eight-lane kernels where the CPU has AVX, unless VTKSHADING_NORMALS_SIMD=sse2 asks for
// the baseline (the tests run both).
bool UseAVXKernels()
{
#if VTKSHADING_CORE_AVX
  const char* want = std::getenv("VTKSHADING_NORMALS_SIMD");
  return vtkShadingCore::HasAVX() && !(want && std::strcmp(want, "sse2") == 0);
#else
  return false;
#endif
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

// The sums of the points one block owns, [Begin, Begin + Size): Acc[i] belongs to point
// Begin + i, and Acc[Size] is a sink slot that takes the corners of other points (never read).
struct BlockSums
{
  vtkIdType Begin;
  vtkIdType Size;
  Accumulator* Acc;
};

// Triangles [Begin, End) of a connectivity array of 3 ids per triangle.
template <typename TIdT>
struct TriangleRange
{
  const TIdT* Conn;
  vtkIdType Begin;
  vtkIdType End;
  bool SafeLoads; // no triangle uses the last point
  bool Interior;  // every corner is a point of the block, and none is the last point
};

// The ids of one triangle's corners and whether each is a point of the block.
struct CornerIds
{
  vtkIdType Id[3];
  bool In[3];
};

template <typename TIdT>
VTKSHADING_HOT CornerIds LocateCorners(const TIdT* tri, vtkIdType b0, vtkIdType bn)
{
  const vtkIdType i0 = tri[0], i1 = tri[1], i2 = tri[2];
  return { { i0, i1, i2 }, { InBlock(i0, b0, bn), InBlock(i1, b0, bn), InBlock(i2, b0, bn) } };
}

// Turns the n sums of a block into unit normals (or the fallback). Returns the fallbacks.
vtkIdType FinalizeBlock(
  const Accumulator* acc, vtkIdType n, const float fallback[3], float* out, bool avx)
{
  const double* sums = &acc->X;
#if VTKSHADING_CORE_AVX
  if (avx)
  {
    return vtkShadingCore::avx::FinalizeSums(sums, n, fallback, out);
  }
#endif
#if VTKSHADING_CORE_SSE2
  (void)avx;
  return vtkShadingCore::sse::FinalizeSums(sums, n, fallback, out);
#else
  (void)avx;
  vtkIdType fallbacks = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const float sum[3] = { static_cast<float>(acc[i].X), static_cast<float>(acc[i].Y),
      static_cast<float>(acc[i].Z) };
    fallbacks +=
      vtkShadingCore::FinalizeNormal(sum, static_cast<float>(acc[i].L1), fallback, out + 3 * i) ? 0
                                                                                                : 1;
  }
  return fallbacks;
#endif
}

// The per-block work: accumulate every contribution to points of the block, in cell order,
// then normalise the block's sums.
template <NormalWeighting W, typename PT, typename IdT>
struct BlockWorker
{
  const PT* Pts;
  vtkIdType LastPoint;
  alignas(16) float LastRow[4]; // the last point's coordinates (float points) and a 0
  bool PoorLocality;
  bool UseAVX; // the eight-lane kernels
  CellsView<IdT> Polys;
  const vtkIdType* StripTris;
  const std::vector<Chunk>* Chunks;
  const std::vector<std::vector<int>>* BlockChunks;
  const std::vector<vtkIdType>* BlockStart;
  float Scale;
  float Fallback[3];
  float* Normals;
  vtkSMPThreadLocal<std::vector<Accumulator>>* Scratch;
  vtkIdType* Fallbacks;  // per block
  vtkIdType* Degenerate; // per block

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
    return i < this->LastPoint ? _mm_loadu_ps(p) : _mm_loadu_ps(this->LastRow);
  }

  // Float points: batches of triangles (eight with AVX where the CPU has it, else four with
  // SSE2) for the chunks inside the block, whose ids go straight to the batches, and for Angle,
  // whose arctangents' latency dominates; one triangle at a time otherwise (measured on a
  // sphere with randomly renumbered points: batches gathered one triangle at a time cost Area
  // and Max 20 to 30 %).
  template <bool Prefetch, typename TIdT>
  void TrianglesSSE(
    const TriangleRange<TIdT>& tris, const BlockSums& block, vtkIdType& degenerate) const
  {
    const float* pts = reinterpret_cast<const float*>(this->Pts);
    double* a = &block.Acc->X;
    const vtkShadingCore::BlockTriangles blk{ pts, this->LastRow, this->LastPoint, tris.SafeLoads,
      block.Begin, block.Size, a, this->Scale };
    if (W == NormalWeighting::Angle || tris.Interior)
    {
#if VTKSHADING_CORE_AVX
      if (this->UseAVX)
      {
        degenerate += vtkShadingCore::avx::AccumulateTriangles<W, Prefetch>(
          tris.Conn, tris.Begin, tris.End, tris.Interior, blk);
        return;
      }
#endif
      degenerate += vtkShadingCore::sse::AccumulateTriangles<W, Prefetch>(
        tris.Conn, tris.Begin, tris.End, tris.Interior, blk);
      return;
    }
    const TIdT* conn = tris.Conn;
    const vtkIdType c0 = tris.Begin, c1 = tris.End, b0 = block.Begin, bn = block.Size;
    const bool safeLoads = tris.SafeLoads;
    __m128 c[3];
    for (vtkIdType t = c0; t < c1; ++t)
    {
      const TIdT* tri = conn + 3 * t;
      if (Prefetch && t + vtkShadingCore::kPrefetchTriangles < c1)
      {
        vtkShadingCore::PrefetchTriangle(tri + 3 * vtkShadingCore::kPrefetchTriangles, blk);
      }
      const CornerIds v = LocateCorners(tri, b0, bn);
      if (!(v.In[0] | v.In[1] | v.In[2]))
      {
        continue;
      }
      const __m128 p0 = safeLoads ? _mm_loadu_ps(pts + 3 * v.Id[0]) : this->Load(v.Id[0]);
      const __m128 p1 = safeLoads ? _mm_loadu_ps(pts + 3 * v.Id[1]) : this->Load(v.Id[1]);
      const __m128 p2 = safeLoads ? _mm_loadu_ps(pts + 3 * v.Id[2]) : this->Load(v.Id[2]);
      if (!vtkShadingCore::sse::TriangleCorners<W>(p0, p1, p2, this->Scale, c))
      {
        degenerate += v.In[0] ? 1 : 0;
        continue;
      }
      // Corners outside the block go to the sink slot at index bn (never read): no branches.
      using vtkShadingCore::sse::Pack;
      Pack::AddCorner(a + 4 * (v.In[0] ? v.Id[0] - b0 : bn), c[0]);
      Pack::AddCorner(a + 4 * (v.In[1] ? v.Id[1] - b0 : bn), c[1]);
      Pack::AddCorner(a + 4 * (v.In[2] ? v.Id[2] - b0 : bn), c[2]);
    }
  }
#endif

  // Face normals and weights of triangles [Begin, End), added to the sums of the block's points.
  template <typename TIdT>
  void Triangles(
    const TriangleRange<TIdT>& tris, const BlockSums& block, vtkIdType& degenerate) const
  {
#if VTKSHADING_CORE_SSE2
    if (std::is_same<PT, float>::value)
    {
      if (this->PoorLocality)
      {
        this->TrianglesSSE<true>(tris, block, degenerate);
      }
      else
      {
        this->TrianglesSSE<false>(tris, block, degenerate);
      }
      return;
    }
#endif
    const TIdT* conn = tris.Conn;
    const vtkIdType c0 = tris.Begin, c1 = tris.End, b0 = block.Begin, bn = block.Size;
    Accumulator* acc = block.Acc;
    vtkShadingCore::Corner c[3];
    for (vtkIdType t = c0; t < c1; ++t)
    {
      const CornerIds v = LocateCorners(conn + 3 * t, b0, bn);
      if (!(v.In[0] | v.In[1] | v.In[2]))
      {
        continue;
      }
      if (!vtkShadingCore::TriangleCorners<W>(
            this->P(v.Id[0]), this->P(v.Id[1]), this->P(v.Id[2]), this->Scale, c))
      {
        degenerate += v.In[0] ? 1 : 0;
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        if (v.In[k])
        {
          Add(acc[v.Id[k] - b0], c[k]);
        }
      }
    }
  }

  // Polys [c0, c1) of any size: triangles as above, larger polygons by Newell's normal.
  void Polygons(vtkIdType c0, vtkIdType c1, const BlockSums& block, vtkIdType& degenerate) const
  {
    const vtkIdType b0 = block.Begin, bn = block.Size;
    Accumulator* acc = block.Acc;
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
        this->Triangles(TriangleRange<IdT>{ ids, 0, 1, false, false }, block, degenerate);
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

  // Every chunk that touches block b, in cell order.
  VTKSHADING_HOT void AccumulateBlock(
    vtkIdType b, const BlockSums& block, vtkIdType& degenerate) const
  {
    for (int k : (*this->BlockChunks)[b])
    {
      const Chunk& ch = (*this->Chunks)[k];
      // With locality, blocks are the mask's bits: a chunk of one bit lies inside this block.
      const bool interior = !this->PoorLocality && ch.SafeLoads && (ch.Mask & (ch.Mask - 1)) == 0;
      switch (ch.Kind)
      {
        case PolyTriangles:
          // The chunk's cells are triangles, but the cells before it need not be: its
          // connectivity starts at its first cell's offset, not at 3 x its first cell.
          this->Triangles(TriangleRange<IdT>{ this->Polys.Conn + this->Polys.Offsets[ch.Begin], 0,
                            ch.End - ch.Begin, ch.SafeLoads, interior },
            block, degenerate);
          break;
        case PolyGeneral:
          this->Polygons(ch.Begin, ch.End, block, degenerate);
          break;
        default:
          this->Triangles(
            TriangleRange<vtkIdType>{ this->StripTris, ch.Begin, ch.End, ch.SafeLoads, interior },
            block, degenerate);
          break;
      }
    }
  }

  void Initialize() {}

  void operator()(vtkIdType firstBlock, vtkIdType lastBlock)
  {
    std::vector<Accumulator>& scratch = this->Scratch->Local();
    for (vtkIdType b = firstBlock; b < lastBlock; ++b)
    {
      vtkIdType& fallbacks = this->Fallbacks[b];
      vtkIdType& degenerate = this->Degenerate[b];
      const vtkIdType b0 = (*this->BlockStart)[b];
      const vtkIdType bn = (*this->BlockStart)[b + 1] - b0;
      if (static_cast<vtkIdType>(scratch.size()) < bn + 1)
      {
        scratch.resize(bn + 1); // + the sink slot
      }
      Accumulator* acc = scratch.data();
      std::fill(acc, acc + bn, Accumulator{ 0.f, 0.f, 0.f, 0.f });
      this->AccumulateBlock(b, BlockSums{ b0, bn, acc }, degenerate);
      fallbacks += FinalizeBlock(acc, bn, this->Fallback, this->Normals + 3 * b0, this->UseAVX);
    }
  }

  void Reduce() {}
};

// The main pass for one weighting, point type and id type: the blocks in a few waves.
template <NormalWeighting W, typename PT, typename IdT>
AccumulateCounts RunBlocks(const AccumulateInput& input, const PT* pts, float* normals)
{
  const TopologyCache& topo = *input.Topology;
  BlockWorker<W, PT, IdT> worker;
  worker.Pts = pts;
  worker.LastPoint = static_cast<vtkIdType>(topo.BlockStart.back()) - 1;
  worker.PoorLocality = !topo.GoodLocality;
  worker.UseAVX = UseAVXKernels();
  for (int k = 0; k < 4; ++k)
  {
    worker.LastRow[k] =
      k < 3 && worker.LastPoint >= 0 ? static_cast<float>(pts[3 * worker.LastPoint + k]) : 0.0f;
  }
  if (input.Polys && input.Polys->GetNumberOfCells() > 0)
  {
    worker.Polys = MakeView<IdT>(input.Polys);
  }
  worker.StripTris = topo.StripTris.data();
  worker.Chunks = &topo.Chunks;
  worker.BlockChunks = &topo.BlockChunks;
  worker.BlockStart = &topo.BlockStart;
  worker.Scale = input.Scale;
  std::copy(input.Fallback, input.Fallback + 3, worker.Fallback);
  worker.Normals = normals;
  const vtkIdType nBlocks = static_cast<vtkIdType>(topo.BlockChunks.size());
  std::vector<vtkIdType> perBlock(2 * nBlocks, 0);
  worker.Scratch = &input.Scratch->Blocks;
  worker.Fallbacks = perBlock.data();
  worker.Degenerate = perBlock.data() + nBlocks;
  // Small meshes: every block on the calling thread. Otherwise a few waves so progress can be
  // reported from the calling thread.
  const bool serial = static_cast<vtkIdType>(topo.Chunks.size()) <= kSerialChunks;
  const vtkIdType waves = !serial && nBlocks >= 8 ? 4 : 1;
  for (vtkIdType w = 0; w < waves; ++w)
  {
    const vtkIdType b0 = nBlocks * w / waves, b1 = nBlocks * (w + 1) / waves;
    ForRange(b0, b1, 1, serial ? nBlocks : 0, worker);
    input.Progress->UpdateProgress(
      0.3 + 0.6 * static_cast<double>(w + 1) / static_cast<double>(waves));
  }
  AccumulateCounts counts;
  for (vtkIdType b = 0; b < nBlocks; ++b)
  {
    counts.Fallbacks += worker.Fallbacks[b];
    counts.Degenerate += worker.Degenerate[b];
  }
  return counts;
}

template <typename PT, typename IdT>
AccumulateCounts DispatchWeighting(const AccumulateInput& input, const PT* pts, float* normals)
{
  switch (input.Weighting)
  {
    case vtkVertexNormals::UNIFORM:
      return RunBlocks<NormalWeighting::Uniform, PT, IdT>(input, pts, normals);
    case vtkVertexNormals::ANGLE:
      return RunBlocks<NormalWeighting::Angle, PT, IdT>(input, pts, normals);
    case vtkVertexNormals::MAX:
      return RunBlocks<NormalWeighting::Max, PT, IdT>(input, pts, normals);
    default:
      return RunBlocks<NormalWeighting::Area, PT, IdT>(input, pts, normals);
  }
}
} // namespace

namespace vtkVertexNormalsPrivate
{
//------------------------------------------------------------------------------
float ContributionScale(const double bounds[6], int weighting)
{
  const double dx = bounds[1] - bounds[0], dy = bounds[3] - bounds[2], dz = bounds[5] - bounds[4];
  double diag = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(diag > 0.0) || !std::isfinite(diag))
  {
    diag = 1.0;
  }
  float scale = 1.0f;
  if (weighting == vtkVertexNormals::AREA)
  {
    scale = static_cast<float>(1.0 / (diag * diag));
  }
  else if (weighting == vtkVertexNormals::MAX)
  {
    scale = static_cast<float>(diag * diag);
  }
  if (!std::isfinite(scale) || !(scale > 0.0f))
  {
    scale = 1.0f;
  }
  // A power of two: scaling is then exact, so a piece of a mesh (other bounds) gets the normals
  // of the whole mesh.
  return std::ldexp(1.0f, std::ilogb(scale));
}

//------------------------------------------------------------------------------
const char* KernelInstructionSet()
{
  if (UseAVXKernels())
  {
    return "AVX";
  }
  return VTKSHADING_CORE_SSE2 ? "SSE2" : "scalar";
}

//------------------------------------------------------------------------------
AccumulateCounts AccumulateNormals(const AccumulateInput& input, float* normals)
{
  const vtkIdType numPolys = input.Polys ? input.Polys->GetNumberOfCells() : 0;
  const bool ids64 = numPolys == 0 || input.Polys->IsStorage64Bit();
  AccumulateCounts counts;
  input.Points->Visit(
    [&](auto* pts)
    {
      DispatchIdType(ids64,
        [&](auto id)
        {
          using PT = std::remove_const_t<std::remove_pointer_t<decltype(pts)>>;
          counts = DispatchWeighting<PT, decltype(id)>(input, pts, normals);
        });
    });
  return counts;
}
} // namespace vtkVertexNormalsPrivate
