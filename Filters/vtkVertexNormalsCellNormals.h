// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkVertexNormalsCellNormals.h
 * @brief  The optional cell normals of vtkVertexNormals (private, not installed).
 */
#ifndef vtkVertexNormalsCellNormals_h
#define vtkVertexNormalsCellNormals_h

#include "vtkFloatArray.h"
#include "vtkSmartPointer.h"

class vtkPolyData;

namespace vtkVertexNormalsPrivate
{
struct PointsView;

// The unit normal of every cell of `mesh`, computed in double: Newell's normal for polygons,
// the sum of the triangles' normals for strips, (0,0,0) for vertex and line cells and
// `fallback` for degenerate faces. Named "Normals", in the mesh's cell order.
vtkSmartPointer<vtkFloatArray> ComputeCellNormals(
  vtkPolyData* mesh, const PointsView& points, const float fallback[3]);
} // namespace vtkVertexNormalsPrivate

#endif
