// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVertexNormalsTopology.h"

#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"
#include "vtkVertexNormalsSMP.h"

#include <algorithm>

namespace
{
using namespace vtkVertexNormalsPrivate;

// Blocks of points own their sums; there are at most 64 of them (one mask bit each).
constexpr int kMaxBlocks = 64;
constexpr int kMinBlockShift = 12;
constexpr int kMaxPreferredShift = 16; // 64k points: a 1 MB accumulator block

// log2 of the block size: about 16 blocks (load balance with few scanned overlaps), 4k to 64k
// points each, and never more than 64.
int BlockShift(vtkIdType numPts)
{
  int shift = kMinBlockShift;
  while (shift < kMaxPreferredShift && (numPts >> (shift + 1)) >= 16)
  {
    ++shift;
  }
  while ((numPts >> shift) >= kMaxBlocks)
  {
    ++shift;
  }
  return shift;
}

// Appends chunks of kChunkCells cells covering [0, numCells).
void AppendChunks(std::vector<Chunk>& chunks, vtkIdType numCells, ChunkKind kind)
{
  for (vtkIdType c = 0; c < numCells; c += kChunkCells)
  {
    Chunk ch;
    ch.Begin = c;
    ch.End = std::min(numCells, c + kChunkCells);
    ch.Kind = kind;
    chunks.push_back(ch);
  }
}

// Computes the analysis of polys chunks: masks, triangle-only flags, offsets and id validity.
template <typename IdT>
struct AnalyzeChunks
{
  CellsView<IdT> Cells;
  std::vector<Chunk>* Chunks;
  vtkIdType NumPoints;
  vtkIdType ConnSize;
  int Shift;

  void Initialize() {}
  void operator()(vtkIdType first, vtkIdType last)
  {
    for (vtkIdType k = first; k < last; ++k)
    {
      this->Analyze((*this->Chunks)[k]);
    }
  }
  void Reduce() {}

  void Analyze(Chunk& ch) const
  {
    const IdT* off = this->Cells.Offsets;
    const vtkIdType c0 = ch.Begin, c1 = ch.End;
    // Every offset of the chunk in [off[c0], off[c1]] inside [0, ConnSize]: the reads below stay
    // in the connectivity array whatever the other chunks hold.
    bool allTri = true, monotone = true;
    for (vtkIdType c = c0; c < c1; ++c)
    {
      const vtkIdType d = static_cast<vtkIdType>(off[c + 1]) - static_cast<vtkIdType>(off[c]);
      allTri &= d == 3;
      monotone &= d >= 0;
    }
    const vtkIdType e0 = off[c0], e1 = off[c1];
    ch.BadOffsets = !monotone || e0 < 0 || e1 > this->ConnSize;
    if (ch.BadOffsets)
    {
      return;
    }
    const IdT* conn = this->Cells.Conn;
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
};

// The storage of a cell array, with the sizes the checks need.
template <typename IdT>
struct CellStorage
{
  CellsView<IdT> View;
  vtkIdType NumOffsets = 0;
  vtkIdType ConnSize = 0;
  bool OneComponent = true;
};

template <typename IdT>
CellStorage<IdT> MakeStorage(vtkCellArray* ca)
{
  CellStorage<IdT> s;
  vtkDataArray* off = ca->GetOffsetsArray();
  vtkDataArray* conn = ca->GetConnectivityArray();
  s.NumOffsets = off->GetNumberOfValues();
  s.ConnSize = conn->GetNumberOfValues();
  s.OneComponent = off->GetNumberOfComponents() == 1 && conn->GetNumberOfComponents() == 1;
  if (s.NumOffsets > 0)
  {
    s.View = MakeView<IdT>(ca);
  }
  return s;
}

// The offsets' ends: at least one offset, the first 0, the last the connectivity size.
template <typename IdT>
bool EndsAreValid(const CellStorage<IdT>& s)
{
  return s.OneComponent && s.NumOffsets >= 1 && s.View.Offsets[0] == 0 &&
    static_cast<vtkIdType>(s.View.Offsets[s.NumOffsets - 1]) == s.ConnSize;
}

// Mask and load safety of one chunk of the strips' triangles (their ids are already checked).
void AnalyzeStripChunk(
  Chunk& ch, const std::vector<vtkIdType>& stripTris, const CellSource& cells, int shift)
{
  vtkIdType maxId = 0;
  for (vtkIdType e = 3 * ch.Begin; e < 3 * ch.End; ++e)
  {
    ch.Mask |= uint64_t(1) << ((stripTris[e] >> shift) & 63);
    maxId = std::max(maxId, stripTris[e]);
  }
  ch.SafeLoads = maxId + 1 < cells.NumPoints;
}
} // namespace

namespace vtkVertexNormalsPrivate
{
//------------------------------------------------------------------------------
CellArrayStamp CellArrayStamp::Of(vtkCellArray* ca)
{
  CellArrayStamp s;
  if (ca)
  {
    vtkDataArray* off = ca->GetOffsetsArray();
    vtkDataArray* conn = ca->GetConnectivityArray();
    s = { ca, off, conn, ca->GetMTime(), off->GetMTime(), conn->GetMTime() };
  }
  return s;
}

//------------------------------------------------------------------------------
bool CellArrayStamp::operator==(const CellArrayStamp& o) const
{
  return this->Cells == o.Cells && this->Offsets == o.Offsets && this->Conn == o.Conn &&
    this->CellsTime == o.CellsTime && this->OffsetsTime == o.OffsetsTime &&
    this->ConnTime == o.ConnTime;
}

//------------------------------------------------------------------------------
TopologyKey TopologyKey::Of(const CellSource& cells)
{
  TopologyKey k;
  k.Verts = CellArrayStamp::Of(cells.Verts);
  k.Lines = CellArrayStamp::Of(cells.Lines);
  k.Polys = CellArrayStamp::Of(cells.Polys);
  k.Strips = CellArrayStamp::Of(cells.Strips);
  k.NumPoints = cells.NumPoints;
  k.DataTime = cells.DataTime;
  return k;
}

//------------------------------------------------------------------------------
bool TopologyKey::operator==(const TopologyKey& o) const
{
  return this->Verts == o.Verts && this->Lines == o.Lines && this->Polys == o.Polys &&
    this->Strips == o.Strips && this->NumPoints == o.NumPoints && this->DataTime == o.DataTime;
}

//------------------------------------------------------------------------------
void CheckCellArray(vtkCellArray* ca, vtkIdType numPts, bool& badOffsets, bool& badIds)
{
  if (!ca)
  {
    return;
  }
  DispatchIdType(ca->IsStorage64Bit(),
    [&](auto idType)
    {
      using IdT = decltype(idType);
      const CellStorage<IdT> s = MakeStorage<IdT>(ca);
      if (!EndsAreValid(s))
      {
        badOffsets = true;
        return;
      }
      for (vtkIdType c = 0; c + 1 < s.NumOffsets; ++c)
      {
        badOffsets |= s.View.Offsets[c + 1] < s.View.Offsets[c];
      }
      if (badOffsets)
      {
        return;
      }
      const uint64_t n = static_cast<uint64_t>(numPts);
      uint64_t maxId = 0;
      for (vtkIdType e = 0; e < s.ConnSize; ++e)
      {
        const uint64_t id = static_cast<uint64_t>(static_cast<vtkIdType>(s.View.Conn[e]));
        maxId = id > maxId ? id : maxId;
      }
      badIds |= s.ConnSize > 0 && maxId >= n;
    });
}

//------------------------------------------------------------------------------
TopologyCache::Status TopologyCache::Update(const CellSource& cells)
{
  TopologyKey key = TopologyKey::Of(cells);
  if (!this->Valid || !(key == this->Key))
  {
    this->Valid = false;
    const Status status = this->Analyze(cells);
    if (status != Status::Built)
    {
      this->Chunks.clear();
      this->StripTris.clear();
      this->BlockChunks.clear();
      this->BlockStart.clear();
      return status;
    }
    this->Key = key;
    this->Valid = true;
    return Status::Built;
  }
  if (!this->GoodLocality &&
    static_cast<int>(this->BlockChunks.size()) != vtkSMPTools::GetEstimatedNumberOfThreads())
  {
    // Poor locality: re-split per thread count (results do not depend on it).
    this->SplitPerThread(this->BlockChunks[0], cells.NumPoints);
  }
  return Status::Reused;
}

//------------------------------------------------------------------------------
// The verts and lines (checked only), the chunks of the polys, then of the strips' triangles,
// then the blocks that scan them.
TopologyCache::Status TopologyCache::Analyze(const CellSource& cells)
{
  const int shift = BlockShift(cells.NumPoints);
  this->Chunks.clear();
  this->StripTris.clear();
  bool badOffsets = false, badIds = false;
  CheckCellArray(cells.Verts, cells.NumPoints, badOffsets, badIds);
  CheckCellArray(cells.Lines, cells.NumPoints, badOffsets, badIds);
  CheckCellArray(cells.Strips, cells.NumPoints, badOffsets, badIds);
  if (badOffsets || badIds)
  {
    return badOffsets ? Status::BadOffsets : Status::BadIds;
  }
  const Status polys = this->AnalyzePolys(cells, shift);
  if (polys != Status::Built)
  {
    return polys;
  }
  this->DecomposeStrips(cells, shift);
  this->AssignBlocks(cells.NumPoints, shift);
  return Status::Built;
}

//------------------------------------------------------------------------------
// One chunk per kChunkCells polys, analysed in parallel (serially when there are few).
TopologyCache::Status TopologyCache::AnalyzePolys(const CellSource& cells, int shift)
{
  vtkCellArray* polys = cells.Polys;
  if (!polys)
  {
    return Status::Built;
  }
  Status status = Status::Built;
  DispatchIdType(polys->IsStorage64Bit(),
    [&](auto id)
    {
      using IdT = decltype(id);
      const CellStorage<IdT> s = MakeStorage<IdT>(polys);
      if (!EndsAreValid(s))
      {
        status = Status::BadOffsets;
        return;
      }
      AppendChunks(this->Chunks, s.NumOffsets - 1, PolyTriangles);
      const vtkIdType numChunks = static_cast<vtkIdType>(this->Chunks.size());
      AnalyzeChunks<IdT> an{ s.View, &this->Chunks, cells.NumPoints, s.ConnSize, shift };
      ForRange(0, numChunks, 16, kSerialChunks, an);
    });
  for (const Chunk& ch : this->Chunks)
  {
    if (ch.BadOffsets)
    {
      return Status::BadOffsets;
    }
    if (ch.BadIds)
    {
      status = Status::BadIds;
    }
  }
  return status;
}

//------------------------------------------------------------------------------
// Strips become triangles (odd triangles flipped so all keep the strip's orientation), chunked
// like the polys.
void TopologyCache::DecomposeStrips(const CellSource& cells, int shift)
{
  vtkCellArray* strips = cells.Strips;
  const vtkIdType numStrips = strips ? strips->GetNumberOfCells() : 0;
  if (numStrips <= 0)
  {
    return;
  }
  // CheckCellArray has validated the strips' offsets and ids.
  vtkNew<vtkIdList> ids;
  for (vtkIdType s = 0; s < numStrips; ++s)
  {
    strips->GetCellAtId(s, ids);
    const vtkIdType np = ids->GetNumberOfIds();
    for (vtkIdType i = 0; i + 2 < np; ++i)
    {
      const vtkIdType a = ids->GetId(i);
      const vtkIdType b = ids->GetId((i & 1) ? i + 2 : i + 1);
      const vtkIdType d = ids->GetId((i & 1) ? i + 1 : i + 2);
      this->StripTris.insert(this->StripTris.end(), { a, b, d });
    }
  }
  const size_t first = this->Chunks.size();
  AppendChunks(this->Chunks, static_cast<vtkIdType>(this->StripTris.size() / 3), StripTriangles);
  for (size_t k = first; k < this->Chunks.size(); ++k)
  {
    AnalyzeStripChunk(this->Chunks[k], this->StripTris, cells, shift);
  }
}

//------------------------------------------------------------------------------
// Blocks: fixed power-of-two ranges when the mesh has locality; otherwise one contiguous range
// per thread, each scanning every chunk. Either way each point's sum is accumulated in cell
// order, so the result does not depend on the partition.
void TopologyCache::AssignBlocks(vtkIdType numPts, int shift)
{
  const int nBlocks = static_cast<int>((numPts + (vtkIdType(1) << shift) - 1) >> shift);
  vtkIdType scanned = 0, total = 0;
  for (const Chunk& ch : this->Chunks)
  {
    const vtkIdType cells = ch.End - ch.Begin;
    scanned += cells * static_cast<vtkIdType>(__builtin_popcountll(ch.Mask));
    total += cells;
  }
  this->GoodLocality = scanned <= 2 * total || nBlocks <= 2;
  this->BlockChunks.clear();
  this->BlockStart.clear();
  if (!this->GoodLocality)
  {
    std::vector<int> all(this->Chunks.size());
    for (int k = 0; k < static_cast<int>(all.size()); ++k)
    {
      all[k] = k;
    }
    this->SplitPerThread(std::move(all), numPts);
    return;
  }
  this->BlockChunks.resize(nBlocks);
  for (int b = 0; b <= nBlocks; ++b)
  {
    this->BlockStart.push_back(std::min(numPts, vtkIdType(b) << shift));
  }
  for (int k = 0; k < static_cast<int>(this->Chunks.size()); ++k)
  {
    for (int b = 0; b < nBlocks; ++b)
    {
      if (this->Chunks[k].Mask & (uint64_t(1) << b))
      {
        this->BlockChunks[b].push_back(k);
      }
    }
  }
}

//------------------------------------------------------------------------------
// One block per thread, each scanning `chunks`, the points split evenly.
void TopologyCache::SplitPerThread(std::vector<int> chunks, vtkIdType numPts)
{
  const int p = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  this->BlockChunks.assign(p, chunks);
  this->BlockStart.clear();
  for (int b = 0; b <= p; ++b)
  {
    this->BlockStart.push_back(numPts * b / p);
  }
}

} // namespace vtkVertexNormalsPrivate
