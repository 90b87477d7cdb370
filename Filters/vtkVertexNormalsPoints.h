// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkVertexNormalsPoints.h
 * @brief  Point access of vtkVertexNormals (private, not installed): the points as one raw
 *         float or double array, and their validation (finite check and bounds) in one pass.
 */
#ifndef vtkVertexNormalsPoints_h
#define vtkVertexNormalsPoints_h

#include "vtkDataArray.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

class vtkPoints;

namespace vtkVertexNormalsPrivate
{
// The points as a contiguous float or double array (other types are converted to double).
struct PointsView
{
  vtkSmartPointer<vtkDataArray> Hold; // keeps a converted copy alive
  const void* Data = nullptr;
  bool IsFloat = false;
  vtkIdType Count = 0;

  // Calls f(pts) with pts the points as `const float*` or `const double*`.
  template <typename Functor>
  void Visit(Functor&& f) const
  {
    if (this->IsFloat)
    {
      f(static_cast<const float*>(this->Data));
    }
    else
    {
      f(static_cast<const double*>(this->Data));
    }
  }
};

PointsView MakePointsView(vtkPoints* points);

// What one pass over the points found.
struct PointsScan
{
  double Bounds[6];        // xmin, xmax, ymin, ymax, zmin, zmax
  vtkIdType NonFinite = 0; // 0 when every coordinate is finite
};

// Finite check and bounds of the points in one parallel pass.
PointsScan ScanPoints(const PointsView& points);
} // namespace vtkVertexNormalsPrivate

#endif
