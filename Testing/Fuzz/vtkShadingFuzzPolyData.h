// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingFuzzPolyData.h
 * @brief  The fuzz harnesses' poly data from bytes: float or double points with hard values,
 *         vertex, line, polygon and strip cells with ids out of range and negative, duplicates,
 *         sometimes raw offsets that do not match the connectivity, point normals and scalars
 *         with NaN or too few tuples.
 */
#ifndef vtkShadingFuzzPolyData_h
#define vtkShadingFuzzPolyData_h

#include "vtkShadingFuzzInput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

namespace vtkShadingFuzz
{

/// A cell array of up to `maxCells` cells over `points` points (ids mostly in range); one in 16
/// gets raw offsets (possibly inconsistent with the connectivity).
inline vtkSmartPointer<vtkCellArray> FuzzCells(Input& in, vtkIdType points, int maxCells)
{
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const int n = static_cast<int>(in.Int(0, maxCells));
  if (in.OneIn(16))
  {
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    for (int k = 0; k <= n; ++k)
    {
      offsets->InsertNextValue(in.Int(-2, 3 * n + 2));
    }
    for (int k = static_cast<int>(in.Int(0, 3 * n + 3)); k > 0; --k)
    {
      connectivity->InsertNextValue(in.Int(-2, points + 1));
    }
    cells->SetData(offsets, connectivity);
    return cells;
  }
  for (int c = 0; c < n; ++c)
  {
    const int size = static_cast<int>(in.Int(0, 6));
    cells->InsertNextCell(size);
    for (int k = 0; k < size; ++k)
    {
      const bool wild = in.OneIn(32);
      cells->InsertCellPoint(
        wild ? in.Int(-3, points + 3) : in.Int(0, points > 0 ? points - 1 : 0));
    }
  }
  return cells;
}

/// A poly data from bytes (see the file's description).
inline vtkSmartPointer<vtkPolyData> FuzzPolyData(Input& in, int maxPoints = 24)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  if (in.Bool())
  {
    points->SetDataTypeToDouble();
  }
  const int np = static_cast<int>(in.Int(0, maxPoints));
  const double scale = in.OneIn(8) ? in.Double(1e20) : 1.0;
  for (int i = 0; i < np; ++i)
  {
    const double x = in.Double(), y = in.Double();
    points->InsertNextPoint(scale * x, scale * y, scale * in.Double());
  }
  pd->SetPoints(points);
  pd->SetVerts(FuzzCells(in, np, 3));
  pd->SetLines(FuzzCells(in, np, 3));
  pd->SetPolys(FuzzCells(in, np, 16));
  pd->SetStrips(FuzzCells(in, np, 3));
  if (in.Bool())
  {
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    const int nn = in.OneIn(16) ? static_cast<int>(in.Int(0, np)) : np;
    for (int i = 0; i < nn; ++i)
    {
      const double x = in.Double(1.0), y = in.Double(1.0);
      normals->InsertNextTuple3(x, y, in.Double(1.0));
    }
    pd->GetPointData()->SetNormals(normals);
  }
  if (in.OneIn(4))
  {
    vtkNew<vtkDoubleArray> scalars;
    scalars->SetName("Scalars");
    const int ns = in.OneIn(8) ? static_cast<int>(in.Int(0, np)) : np;
    for (int i = 0; i < ns; ++i)
    {
      scalars->InsertNextValue(in.Double());
    }
    pd->GetPointData()->SetScalars(scalars);
  }
  return pd;
}

} // namespace vtkShadingFuzz

#endif
