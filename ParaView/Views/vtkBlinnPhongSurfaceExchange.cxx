// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongSurfaceExchange.h"

#include "vtkShadingSurfaces.h"

#include "vtkCellArray.h"
#include "vtkCommunicator.h"
#include "vtkIdList.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <vector>

namespace
{
// A rank's surfaces as flat arrays: point coordinates, and [polys size, strips size] followed by
// both connectivities in the legacy (n, ids...) layout.
struct Packed
{
  std::vector<double> Points;
  std::vector<vtkIdType> Cells;
};

void PackCells(vtkCellArray* cells, std::vector<vtkIdType>& out)
{
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
  {
    cells->GetCellAtId(c, ids);
    out.push_back(ids->GetNumberOfIds());
    out.insert(out.end(), ids->begin(), ids->end());
  }
}

Packed Pack(vtkPolyData* pd)
{
  Packed p;
  const vtkIdType n = pd->GetNumberOfPoints();
  p.Points.resize(static_cast<size_t>(3 * n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    pd->GetPoint(i, p.Points.data() + 3 * i);
  }
  std::vector<vtkIdType> polys, strips;
  PackCells(pd->GetPolys(), polys);
  PackCells(pd->GetStrips(), strips);
  p.Cells = { static_cast<vtkIdType>(polys.size()), static_cast<vtkIdType>(strips.size()) };
  p.Cells.insert(p.Cells.end(), polys.begin(), polys.end());
  p.Cells.insert(p.Cells.end(), strips.begin(), strips.end());
  return p;
}

// Appends legacy connectivity [begin, end) to `cells`, ids shifted by `shift`.
void UnpackCells(const vtkIdType* begin, const vtkIdType* end, vtkIdType shift, vtkCellArray* cells)
{
  std::vector<vtkIdType> ids;
  while (begin < end)
  {
    const vtkIdType n = *begin++;
    ids.assign(begin, begin + n);
    for (vtkIdType& id : ids)
    {
      id += shift;
    }
    cells->InsertNextCell(n, ids.data());
    begin += n;
  }
}
}

//------------------------------------------------------------------------------
vtkBlinnPhongSurfaceExchange::vtkBlinnPhongSurfaceExchange()
  : Occluders(vtkSmartPointer<vtkPolyData>::New())
{
}

vtkBlinnPhongSurfaceExchange::~vtkBlinnPhongSurfaceExchange() = default;

//------------------------------------------------------------------------------
void vtkBlinnPhongSurfaceExchange::Clear()
{
  if (this->Occluders->GetNumberOfPoints() > 0)
  {
    this->Occluders = vtkSmartPointer<vtkPolyData>::New();
  }
  this->HaveSignature = false;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkBlinnPhongSurfaceExchange::Exchange(
  vtkMultiProcessController* controller, vtkRenderer* renderer)
{
  return this->Exchange(controller, vtkShadingSurfaces::Signature(renderer),
    [renderer](vtkPolyData* local) { vtkShadingSurfaces::Collect(renderer, local); });
}

//------------------------------------------------------------------------------
vtkPolyData* vtkBlinnPhongSurfaceExchange::Exchange(vtkMultiProcessController* controller,
  vtkMTimeType signature, const std::function<void(vtkPolyData*)>& collect)
{
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  if (ranks < 2)
  {
    this->Clear();
    return this->Occluders;
  }
  int changed = (!this->HaveSignature || signature != this->LastSignature) ? 1 : 0, anyChanged = 0;
  controller->AllReduce(&changed, &anyChanged, 1, vtkCommunicator::MAX_OP);
  this->LastSignature = signature;
  this->HaveSignature = true;
  if (!anyChanged)
  {
    return this->Occluders;
  }

  vtkNew<vtkPolyData> local;
  collect(local);
  const Packed mine = Pack(local);
  const vtkIdType sizes[2] = { static_cast<vtkIdType>(mine.Points.size()),
    static_cast<vtkIdType>(mine.Cells.size()) };
  std::vector<vtkIdType> all(2 * static_cast<size_t>(ranks));
  controller->AllGather(sizes, all.data(), 2);
  std::vector<vtkIdType> pointLengths(ranks), pointOffsets(ranks), cellLengths(ranks),
    cellOffsets(ranks);
  vtkIdType points = 0, cells = 0;
  for (int r = 0; r < ranks; ++r)
  {
    pointLengths[r] = all[2 * r];
    cellLengths[r] = all[2 * r + 1];
    pointOffsets[r] = points;
    cellOffsets[r] = cells;
    points += pointLengths[r];
    cells += cellLengths[r];
  }
  std::vector<double> allPoints(static_cast<size_t>(points) + 1);
  std::vector<vtkIdType> allCells(static_cast<size_t>(cells) + 1);
  controller->AllGatherV(
    mine.Points.data(), allPoints.data(), sizes[0], pointLengths.data(), pointOffsets.data());
  controller->AllGatherV(
    mine.Cells.data(), allCells.data(), sizes[1], cellLengths.data(), cellOffsets.data());

  // The others' surfaces, rank by rank, as one poly data.
  const int me = controller->GetLocalProcessId();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys, strips;
  this->BytesReceived = 0;
  for (int r = 0; r < ranks; ++r)
  {
    if (r == me || cellLengths[r] < 2)
    {
      continue;
    }
    const vtkIdType shift = pts->GetNumberOfPoints();
    for (vtkIdType i = 0; i < pointLengths[r]; i += 3)
    {
      pts->InsertNextPoint(allPoints.data() + pointOffsets[r] + i);
    }
    const vtkIdType* c = allCells.data() + cellOffsets[r];
    UnpackCells(c + 2, c + 2 + c[0], shift, polys);
    UnpackCells(c + 2 + c[0], c + 2 + c[0] + c[1], shift, strips);
    this->BytesReceived +=
      pointLengths[r] * vtkIdType(sizeof(double)) + cellLengths[r] * vtkIdType(sizeof(vtkIdType));
  }
  this->BytesSent = sizes[0] * vtkIdType(sizeof(double)) + sizes[1] * vtkIdType(sizeof(vtkIdType));
  this->Occluders = vtkSmartPointer<vtkPolyData>::New();
  this->Occluders->SetPoints(pts);
  this->Occluders->SetPolys(polys);
  this->Occluders->SetStrips(strips);
  ++this->Exchanges;
  return this->Occluders;
}
