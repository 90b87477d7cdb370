// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkVertexNormalsTopology.h
 * @brief  Cell analysis of vtkVertexNormals (private, not installed).
 *
 * The faces are cut into chunks of kChunkCells cells (polys, then the triangles of the strips);
 * a chunk is the unit of work of the accumulation. The points are cut into at most 64 blocks,
 * each owning the sums of its points; a chunk's mask says which blocks its cells touch, and each
 * block scans only the chunks that touch it, in cell order. TopologyCache keeps that analysis
 * while the cell arrays and the number of points are unchanged.
 */
#ifndef vtkVertexNormalsTopology_h
#define vtkVertexNormalsTopology_h

#include "vtkCellArray.h"
#include "vtkType.h"

#include <cstdint>
#include <vector>

namespace vtkVertexNormalsPrivate
{
// Cells per chunk of the topology analysis; a chunk is the unit of work of the main pass.
constexpr vtkIdType kChunkCells = 2048;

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

// Read-only view of one vtkCellArray's raw storage.
template <typename IdT>
struct CellsView
{
  const IdT* Offsets = nullptr;
  const IdT* Conn = nullptr;
};

template <typename IdT>
inline CellsView<IdT> MakeView(vtkCellArray* ca)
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

// Calls f(IdT()) with IdT the id type of a cell array's storage (64-bit when `ids64`).
template <typename Functor>
inline void DispatchIdType(bool ids64, Functor&& f)
{
  if (ids64)
  {
    f(vtkTypeInt64());
  }
  else
  {
    f(vtkTypeInt32());
  }
}

// The cells whose topology is analysed, and the number of points they may reference.
struct CellSource
{
  vtkCellArray* Polys = nullptr;
  vtkCellArray* Strips = nullptr;
  vtkIdType NumPoints = 0;
};

// Chunks and blocks of one mesh, kept while its cells are unchanged.
class TopologyCache
{
public:
  enum class Status
  {
    Reused, // the cells are unchanged: the previous analysis holds
    Built,  // the analysis ran
    BadIds  // some cell references a point id outside [0, NumPoints): nothing is kept
  };

  Status Update(const CellSource& cells);

  std::vector<Chunk> Chunks;
  std::vector<vtkIdType> StripTris; // triangles of the strips, 3 ids each, winding corrected
  std::vector<std::vector<int>> BlockChunks; // per block, the chunks that touch it, in order
  std::vector<vtkIdType> BlockStart;         // block b owns points [BlockStart[b], [b + 1])
  bool GoodLocality = true;

private:
  bool Matches(const CellSource& cells) const;
  bool Analyze(const CellSource& cells);
  bool AnalyzePolys(const CellSource& cells, int shift);
  bool DecomposeStrips(const CellSource& cells, int shift);
  void AssignBlocks(vtkIdType numPts, int shift);
  void SplitPerThread(std::vector<int> chunks, vtkIdType numPts);
  void Remember(const CellSource& cells);

  // Cache key: valid while these cell arrays and the number of points are unchanged.
  vtkCellArray* Polys = nullptr;
  vtkMTimeType PolysTime = 0;
  vtkCellArray* Strips = nullptr;
  vtkMTimeType StripsTime = 0;
  vtkIdType NumPoints = -1;
  bool Valid = false;
};
} // namespace vtkVertexNormalsPrivate

#endif
