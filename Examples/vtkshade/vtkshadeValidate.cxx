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

// A cell array's offsets, every id of its cells, and (minPoints > 0) each cell's size: VTK's
// filters index a polygon's or a strip's first points unchecked.
std::string CellArrayProblem(
  vtkCellArray* cells, const char* what, vtkIdType points, vtkIdType minPoints = 0)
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
    if (npts < minPoints)
    {
      return std::string(what) + " " + std::to_string(c) + " has " + std::to_string(npts) +
        " points (at least " + std::to_string(minPoints) + " needed)";
    }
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

// Why a cell of `type` cannot have `npts` points (empty when it can): the fixed point counts of
// VTK's linear and quadratic cells, the minimum of its variable-size ones; a type outside them
// is refused (vtkGeometryFilter walks each cell's faces by its type, unchecked).
std::string CellTypeProblem(int type, vtkIdType npts)
{
  struct Rule
  {
    int Type;
    vtkIdType Points; // exact, or the minimum when Variable
    bool Variable;
  };
  static const Rule rules[] = { { VTK_EMPTY_CELL, 0, false }, { VTK_VERTEX, 1, false },
    { VTK_POLY_VERTEX, 1, true }, { VTK_LINE, 2, false }, { VTK_POLY_LINE, 2, true },
    { VTK_TRIANGLE, 3, false }, { VTK_TRIANGLE_STRIP, 3, true }, { VTK_POLYGON, 3, true },
    { VTK_PIXEL, 4, false }, { VTK_QUAD, 4, false }, { VTK_TETRA, 4, false },
    { VTK_VOXEL, 8, false }, { VTK_HEXAHEDRON, 8, false }, { VTK_WEDGE, 6, false },
    { VTK_PYRAMID, 5, false }, { VTK_PENTAGONAL_PRISM, 10, false },
    { VTK_HEXAGONAL_PRISM, 12, false }, { VTK_QUADRATIC_EDGE, 3, false },
    { VTK_QUADRATIC_TRIANGLE, 6, false }, { VTK_QUADRATIC_QUAD, 8, false },
    { VTK_QUADRATIC_POLYGON, 6, true }, { VTK_QUADRATIC_TETRA, 10, false },
    { VTK_QUADRATIC_HEXAHEDRON, 20, false }, { VTK_QUADRATIC_WEDGE, 15, false },
    { VTK_QUADRATIC_PYRAMID, 13, false }, { VTK_BIQUADRATIC_QUAD, 9, false },
    { VTK_TRIQUADRATIC_HEXAHEDRON, 27, false }, { VTK_QUADRATIC_LINEAR_QUAD, 6, false },
    { VTK_QUADRATIC_LINEAR_WEDGE, 12, false }, { VTK_BIQUADRATIC_QUADRATIC_WEDGE, 18, false },
    { VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON, 24, false }, { VTK_BIQUADRATIC_TRIANGLE, 7, false },
    { VTK_CUBIC_LINE, 4, false }, { VTK_POLYHEDRON, 4, true } };
  for (const Rule& r : rules)
  {
    if (r.Type == type)
    {
      if (r.Variable ? npts >= r.Points : npts == r.Points)
      {
        return "";
      }
      return std::string("has ") + std::to_string(npts) + " points where its type (" +
        std::to_string(type) + ") needs " + (r.Variable ? "at least " : "") +
        std::to_string(r.Points);
    }
  }
  return "has the unsupported cell type " + std::to_string(type);
}

std::string CellTypesProblem(vtkUnstructuredGrid* ug)
{
  vtkCellArray* cells = ug->GetCells();
  vtkUnsignedCharArray* types = ug->GetCellTypesArray();
  const vtkIdType ncells = cells ? cells->GetNumberOfCells() : 0;
  if (ncells == 0)
  {
    return "";
  }
  if (!types || types->GetNumberOfValues() != ncells)
  {
    return std::to_string(types ? types->GetNumberOfValues() : 0) + " cell types for " +
      std::to_string(ncells) + " cells";
  }
  vtkIdTypeArray* locations = ug->GetFaceLocations();
  for (vtkIdType c = 0; c < ncells; ++c)
  {
    const int type = types->GetValue(c);
    std::string p = CellTypeProblem(type, cells->GetCellSize(c));
    if (p.empty() && type == VTK_POLYHEDRON &&
      (!ug->GetFaces() || !locations || c >= locations->GetNumberOfValues() ||
        locations->GetValue(c) < 0))
    {
      p = "is a polyhedron without faces";
    }
    if (!p.empty())
    {
      return "cell " + std::to_string(c) + " " + p;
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
    for (std::string p : { CellArrayProblem(pd->GetVerts(), "vertex", n, 1),
           CellArrayProblem(pd->GetLines(), "line", n, 2),
           CellArrayProblem(pd->GetPolys(), "polygon", n, 3),
           CellArrayProblem(pd->GetStrips(), "strip", n, 3) })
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
    const std::string t = CellTypesProblem(ug);
    return t.empty() ? FacesProblem(ug) : t;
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
