// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVertexNormalsTopology.h"

#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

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
TopologyCache::Status TopologyCache::Update(const CellSource& cells)
{
  if (!this->Matches(cells))
  {
    this->Valid = false;
    if (!this->Analyze(cells))
    {
      this->Chunks.clear();
      this->StripTris.clear();
      return Status::BadIds;
    }
    this->Remember(cells);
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
bool TopologyCache::Matches(const CellSource& cells) const
{
  return this->Valid && this->Polys == cells.Polys && this->Strips == cells.Strips &&
    this->NumPoints == cells.NumPoints &&
    (!cells.Polys || this->PolysTime == cells.Polys->GetMTime()) &&
    (!cells.Strips || this->StripsTime == cells.Strips->GetMTime());
}

//------------------------------------------------------------------------------
// Chunks of the polys, then of the strips' triangles, then the blocks that scan them. Returns
// false when some cell references a point that does not exist.
bool TopologyCache::Analyze(const CellSource& cells)
{
  const int shift = BlockShift(cells.NumPoints);
  this->Chunks.clear();
  this->StripTris.clear();
  if (!this->AnalyzePolys(cells, shift) || !this->DecomposeStrips(cells, shift))
  {
    return false;
  }
  this->AssignBlocks(cells.NumPoints, shift);
  return true;
}

//------------------------------------------------------------------------------
// One chunk per kChunkCells polys, analysed in parallel. Returns false for bad point ids.
bool TopologyCache::AnalyzePolys(const CellSource& cells, int shift)
{
  vtkCellArray* polys = cells.Polys;
  const vtkIdType numPolys = polys ? polys->GetNumberOfCells() : 0;
  AppendChunks(this->Chunks, numPolys, PolyTriangles);
  const vtkIdType numPolyChunks = static_cast<vtkIdType>(this->Chunks.size());
  if (numPolys > 0)
  {
    DispatchIdType(polys->IsStorage64Bit(),
      [&](auto id)
      {
        using IdT = decltype(id);
        AnalyzeChunks<IdT> an{ MakeView<IdT>(polys), &this->Chunks, cells.NumPoints, shift };
        vtkSMPTools::For(0, numPolyChunks, 16, an);
      });
  }
  bool badIds = false;
  for (const Chunk& ch : this->Chunks)
  {
    badIds |= ch.BadIds;
  }
  return !badIds;
}

//------------------------------------------------------------------------------
// Strips become triangles (odd triangles flipped so all keep the strip's orientation), chunked
// like the polys. Returns false for bad point ids.
bool TopologyCache::DecomposeStrips(const CellSource& cells, int shift)
{
  vtkCellArray* strips = cells.Strips;
  const vtkIdType numStrips = strips ? strips->GetNumberOfCells() : 0;
  if (numStrips <= 0)
  {
    return true;
  }
  const vtkIdType numPts = cells.NumPoints;
  bool badIds = false;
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
      this->StripTris.insert(this->StripTris.end(), { a, b, d });
    }
  }
  if (badIds)
  {
    return false;
  }
  const size_t first = this->Chunks.size();
  AppendChunks(this->Chunks, static_cast<vtkIdType>(this->StripTris.size() / 3), StripTriangles);
  for (size_t k = first; k < this->Chunks.size(); ++k)
  {
    AnalyzeStripChunk(this->Chunks[k], this->StripTris, cells, shift);
  }
  return true;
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

//------------------------------------------------------------------------------
void TopologyCache::Remember(const CellSource& cells)
{
  this->Polys = cells.Polys;
  this->PolysTime = cells.Polys ? cells.Polys->GetMTime() : 0;
  this->Strips = cells.Strips;
  this->StripsTime = cells.Strips ? cells.Strips->GetMTime() : 0;
  this->NumPoints = cells.NumPoints;
  this->Valid = true;
}
} // namespace vtkVertexNormalsPrivate
