// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkVertexNormalsAccumulate.h
 * @brief  The main pass of vtkVertexNormals (private, not installed): per block of points, the
 *         face normals and weights of the chunks that touch it are accumulated into the block's
 *         sums in cell order, then each sum becomes a unit normal or the fallback.
 */
#ifndef vtkVertexNormalsAccumulate_h
#define vtkVertexNormalsAccumulate_h

#include "vtkSMPThreadLocal.h"
#include "vtkType.h"

#include <vector>

class vtkAlgorithm;
class vtkCellArray;

namespace vtkVertexNormalsPrivate
{
struct PointsView;
class TopologyCache;

// One point's running sum: the contribution vector and the sum of the contributions' L1 norms.
// Sums in double: the corners are floats of similar magnitude, so their double sum is exact and
// does not depend on the order of the cells (a piece of a distributed mesh, whose ghost cells
// come last, gets the serial normals bit for bit).
struct alignas(32) Accumulator
{
  double X, Y, Z, L1;
};

// Per-thread accumulator blocks, kept by the filter between executions: a vtkSMPThreadLocal is
// costly to construct (VTK 9.1 asks the OS for the CPU count in each constructor) and fresh
// blocks would be page-faulted in again on every execution.
struct AccumulateScratch
{
  vtkSMPThreadLocal<std::vector<Accumulator>> Blocks;
};

// What the main pass reads.
struct AccumulateInput
{
  const PointsView* Points = nullptr;
  vtkCellArray* Polys = nullptr;
  const TopologyCache* Topology = nullptr; // chunks and blocks of Polys and the strips
  int Weighting = 1;                       // a vtkVertexNormals::WeightingType
  float Scale = 1.0f;                      // from ContributionScale
  float Fallback[3] = { 0.0f, 0.0f, 1.0f };
  vtkAlgorithm* Progress = nullptr; // told 0.3 .. 0.9 as the blocks complete
  AccumulateScratch* Scratch = nullptr;
};

// Statistics of the main pass.
struct AccumulateCounts
{
  vtkIdType Fallbacks = 0;  // points that got the fallback normal
  vtkIdType Degenerate = 0; // faces with no usable normal
};

// The factor applied to Area (1/D^2) and Max (D^2) contributions, D the diagonal of `bounds`,
// so that sums stay far from float overflow and underflow; 1 for the other weightings.
float ContributionScale(const double bounds[6], int weighting);

// The instruction set of the float-point kernels this process uses: "AVX", "SSE2" or "scalar"
// (double points always take the scalar kernels). VTKSHADING_NORMALS_SIMD=sse2 turns AVX off.
const char* KernelInstructionSet();

// Writes one unit normal per point (3 floats each) to `normals`.
AccumulateCounts AccumulateNormals(const AccumulateInput& input, float* normals);
} // namespace vtkVertexNormalsPrivate

#endif
