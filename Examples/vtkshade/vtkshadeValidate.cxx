// SPDX-License-Identifier: BSD-3-Clause
// See vtkshadeValidate.h.
#include "vtkshadeValidate.h"

#include "vtkshadeErrors.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkSmartPointer.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <string>

namespace vtkshade
{
namespace
{

std::string IdProblem(const char* what, vtkIdType cell, vtkIdType id, vtkIdType points)
{
  return std::string(what) + " " + std::to_string(cell) + " has the point id " +
    std::to_string(id) + ", out of range [0, " + std::to_string(points) + ")";
}

// A cell array's offsets and every id of its cells.
std::string CellArrayProblem(vtkCellArray* cells, const char* what, vtkIdType points)
{
  if (!cells)
  {
    return "";
  }
  if (!cells->IsValid())
  {
    return std::string("the ") + what + " cell array is inconsistent (offsets and connectivity)";
  }
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
  {
    cells->GetCellAtId(c, npts, ids);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      if (ids[k] < 0 || ids[k] >= points)
      {
        return IdProblem(what, c, ids[k], points);
      }
    }
  }
  return "";
}

// The face streams of an unstructured grid's polyhedra: [nfaces, (npts, ids...) x nfaces].
std::string FacesProblem(vtkUnstructuredGrid* ug)
{
  vtkIdTypeArray* faces = ug->GetFaces();
  vtkIdTypeArray* locations = ug->GetFaceLocations();
  if (!faces || !locations)
  {
    return "";
  }
  const vtkIdType size = faces->GetNumberOfValues(), points = ug->GetNumberOfPoints();
  for (vtkIdType c = 0; c < locations->GetNumberOfValues(); ++c)
  {
    vtkIdType at = locations->GetValue(c);
    if (at < 0)
    {
      continue;
    }
    if (at >= size)
    {
      return "polyhedron " + std::to_string(c) + "'s faces are outside their array";
    }
    const vtkIdType nfaces = faces->GetValue(at++);
    for (vtkIdType f = 0; f < nfaces; ++f)
    {
      const vtkIdType npts = at < size ? faces->GetValue(at++) : -1;
      if (npts < 0 || npts > size - at)
      {
        return "polyhedron " + std::to_string(c) + "'s faces are outside their array";
      }
      for (vtkIdType k = 0; k < npts; ++k, ++at)
      {
        const vtkIdType id = faces->GetValue(at);
        if (id < 0 || id >= points)
        {
          return IdProblem("polyhedron", c, id, points);
        }
      }
    }
  }
  return "";
}

std::string GridProblem(vtkDataSet* ds)
{
  if (auto* pd = vtkPolyData::SafeDownCast(ds))
  {
    const vtkIdType n = pd->GetNumberOfPoints();
    for (std::string p :
      { CellArrayProblem(pd->GetVerts(), "vertex", n), CellArrayProblem(pd->GetLines(), "line", n),
        CellArrayProblem(pd->GetPolys(), "polygon", n),
        CellArrayProblem(pd->GetStrips(), "strip", n) })
    {
      if (!p.empty())
      {
        return p;
      }
    }
  }
  else if (auto* ug = vtkUnstructuredGrid::SafeDownCast(ds))
  {
    vtkCellArray* cells = ug->GetCells();
    const std::string p = CellArrayProblem(cells, "cell", ug->GetNumberOfPoints());
    if (!p.empty())
    {
      return p;
    }
    vtkUnsignedCharArray* types = ug->GetCellTypesArray();
    const vtkIdType ncells = cells ? cells->GetNumberOfCells() : 0;
    if (ncells > 0 && (!types || types->GetNumberOfValues() != ncells))
    {
      return std::to_string(types ? types->GetNumberOfValues() : 0) + " cell types for " +
        std::to_string(ncells) + " cells";
    }
    return FacesProblem(ug);
  }
  else if (auto* sg = vtkStructuredGrid::SafeDownCast(ds))
  {
    int d[3];
    sg->GetDimensions(d);
    const long long want = static_cast<long long>(d[0]) * d[1] * d[2];
    if (d[0] < 0 || d[1] < 0 || d[2] < 0 || want != sg->GetNumberOfPoints())
    {
      return std::to_string(sg->GetNumberOfPoints()) + " points for the dimensions " +
        std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " + std::to_string(d[2]);
    }
  }
  else if (auto* rg = vtkRectilinearGrid::SafeDownCast(ds))
  {
    int d[3];
    rg->GetDimensions(d);
    vtkDataArray* coords[3] = { rg->GetXCoordinates(), rg->GetYCoordinates(),
      rg->GetZCoordinates() };
    for (int k = 0; k < 3; ++k)
    {
      if (!coords[k] || coords[k]->GetNumberOfTuples() < d[k])
      {
        return "the rectilinear grid has fewer coordinates than its dimensions";
      }
    }
  }
  return "";
}

// Attribute arrays with fewer tuples than the points (cells) they describe.
std::string AttributeProblem(vtkDataSet* ds)
{
  struct Side
  {
    vtkDataSetAttributes* Data;
    vtkIdType Count;
    const char* Name;
  };
  for (const Side& side : { Side{ ds->GetPointData(), ds->GetNumberOfPoints(), "point" },
         Side{ ds->GetCellData(), ds->GetNumberOfCells(), "cell" } })
  {
    if (!side.Data)
    {
      continue;
    }
    for (int a = 0; a < side.Data->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = side.Data->GetAbstractArray(a);
      if (array && array->GetNumberOfTuples() < side.Count)
      {
        return std::string("the ") + side.Name + " array '" +
          (array->GetName() ? array->GetName() : "(unnamed)") + "' has " +
          std::to_string(array->GetNumberOfTuples()) + " tuples for " + std::to_string(side.Count) +
          " " + side.Name + "s";
      }
    }
  }
  return "";
}

} // namespace

std::string DataSetProblem(vtkDataObject* data)
{
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      const std::string p = DataSetProblem(it->GetCurrentDataObject());
      if (!p.empty())
      {
        return p;
      }
    }
    return "";
  }
  vtkDataSet* ds = vtkDataSet::SafeDownCast(data);
  if (!ds)
  {
    return "";
  }
  const std::string grid = GridProblem(ds);
  return grid.empty() ? AttributeProblem(ds) : grid;
}

void ValidateDataSet(vtkDataObject* data, const std::string& what)
{
  const std::string problem = DataSetProblem(data);
  if (!problem.empty())
  {
    Fail(what + ": " + problem);
  }
}

} // namespace vtkshade
