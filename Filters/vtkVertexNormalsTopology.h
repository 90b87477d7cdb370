// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkVertexNormalsTopology.h
 * @brief  Cell analysis of vtkVertexNormals (private, not installed).
 *
 * The faces are cut into chunks of kChunkCells cells (polys, then the triangles of the strips);
 * a chunk is the unit of work of the accumulation. The points are cut into at most 64 blocks,
 * each owning the sums of its points; a chunk's mask says which blocks its cells touch, and each
 * block scans only the chunks that touch it, in cell order. TopologyCache keeps that analysis
 * while everything it was computed from is unchanged: the poly data's own MTime, the number of
 * points, and for each of the four cell arrays the array, its offsets array and its connectivity
 * array (object and MTime each). VTK 9.1 does not bump a vtkCellArray's MTime when its offsets or
 * connectivity are edited in place and Modified() is called on them, so the arrays are keyed too.
 *
 * The analysis also validates every cell array the output passes on (verts, lines, polys,
 * strips): offsets start at 0, never decrease and end at the connectivity size, and every id is
 * in [0, NumPoints). Nothing that fails reaches the kernels or the output.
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
// Up to this many chunks, the analysis and the main pass run on the calling thread: for small
// meshes the cost of starting parallel work exceeds the work (see vtkshading-bench-normals' sweep).
constexpr vtkIdType kSerialChunks = 4;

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
  bool BadOffsets = false; // some offset of the chunk decreases or leaves [0, connectivity size]
  bool SafeLoads = false;  // no cell uses the last point: 4-float loads stay inside the array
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
  vtkCellArray* Verts = nullptr; // validated only
  vtkCellArray* Lines = nullptr; // validated only
  vtkCellArray* Polys = nullptr;
  vtkCellArray* Strips = nullptr;
  vtkIdType NumPoints = 0;
  vtkMTimeType DataTime = 0; // the poly data's own MTime (vtkObject::GetMTime, not its points')
};

// What a cache entry was computed from, for one cell array: the objects and their MTimes.
struct CellArrayStamp
{
  const void* Cells = nullptr;
  const void* Offsets = nullptr;
  const void* Conn = nullptr;
  vtkMTimeType CellsTime = 0, OffsetsTime = 0, ConnTime = 0;

  static CellArrayStamp Of(vtkCellArray* ca);
  bool operator==(const CellArrayStamp& o) const;
};

// The whole cache key of a topology analysis.
struct TopologyKey
{
  CellArrayStamp Verts, Lines, Polys, Strips;
  vtkIdType NumPoints = -1;
  vtkMTimeType DataTime = 0;

  static TopologyKey Of(const CellSource& cells);
  bool operator==(const TopologyKey& o) const;
};

// Chunks and blocks of one mesh, kept while its cells are unchanged.
class TopologyCache
{
public:
  enum class Status
  {
    Reused,    // the cells are unchanged: the previous analysis holds
    Built,     // the analysis ran
    BadIds,    // some cell references a point id outside [0, NumPoints): nothing is kept
    BadOffsets // some cell array's offsets are inconsistent: nothing is kept
  };

  Status Update(const CellSource& cells);

  std::vector<Chunk> Chunks;
  std::vector<vtkIdType> StripTris; // triangles of the strips, 3 ids each, winding corrected
  std::vector<std::vector<int>> BlockChunks; // per block, the chunks that touch it, in order
  std::vector<vtkIdType> BlockStart;         // block b owns points [BlockStart[b], [b + 1])
  bool GoodLocality = true;

private:
  Status Analyze(const CellSource& cells);
  Status AnalyzePolys(const CellSource& cells, int shift);
  void DecomposeStrips(const CellSource& cells, int shift);
  void AssignBlocks(vtkIdType numPts, int shift);
  void SplitPerThread(std::vector<int> chunks, vtkIdType numPts);

  TopologyKey Key; // what the analysis was computed from
  bool Valid = false;
};

// Checks a cell array's storage: offsets start at 0, never decrease and end at the connectivity
// size (badOffsets), and every id is in [0, numPts) (badIds). An empty or null array passes.
void CheckCellArray(vtkCellArray* ca, vtkIdType numPts, bool& badOffsets, bool& badIds);
} // namespace vtkVertexNormalsPrivate

#endif
