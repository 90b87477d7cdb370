// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVLightVisibility.h"

#include "vtkBlinnPhongSurfaceExchange.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkIdList.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdint>
#include <vector>

vtkStandardNewMacro(vtkPVLightVisibility);
vtkCxxSetObjectMacro(vtkPVLightVisibility, Controller, vtkMultiProcessController);

struct vtkPVLightVisibility::Internals
{
  std::vector<vtkSmartPointer<vtkLight>> PointLights;
  std::vector<vtkSmartPointer<vtkLight>> DirectionalLights;
  vtkBlinnPhongSurfaceExchange Exchange;
};

namespace
{
// Appends the polygons and strips of `in` that are not ghost copies to `out` (points shared).
void AppendOwnedSurfaces(vtkPolyData* in, vtkPolyData* out)
{
  if (!in || !in->GetPoints() || in->GetNumberOfPoints() == 0)
  {
    return;
  }
  vtkUnsignedCharArray* ghosts = in->GetCellData()->GetGhostArray();
  const vtkIdType shift = out->GetPoints()->GetNumberOfPoints();
  for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
  {
    out->GetPoints()->InsertNextPoint(in->GetPoint(i));
  }
  // Cell ids run over verts, lines, polys, strips (the ghost array's order).
  const vtkIdType firstPoly = in->GetNumberOfVerts() + in->GetNumberOfLines();
  vtkIdType cellId = firstPoly;
  vtkNew<vtkIdList> ids;
  for (vtkCellArray* cells : { in->GetPolys(), in->GetStrips() })
  {
    vtkCellArray* target = cells == in->GetPolys() ? out->GetPolys() : out->GetStrips();
    for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c, ++cellId)
    {
      if (ghosts && cellId < ghosts->GetNumberOfValues() &&
        (ghosts->GetValue(cellId) & vtkDataSetAttributes::DUPLICATECELL))
      {
        continue;
      }
      cells->GetCellAtId(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        ids->SetId(k, ids->GetId(k) + shift);
      }
      target->InsertNextCell(ids);
    }
  }
}

// Removes `lights` from the filter's collection; whether there were any.
bool RemoveLights(vtkLightCollection* collection, std::vector<vtkSmartPointer<vtkLight>>& lights)
{
  for (vtkLight* l : lights)
  {
    collection->RemoveItem(l);
  }
  const bool any = !lights.empty();
  lights.clear();
  return any;
}
}

//------------------------------------------------------------------------------
vtkPVLightVisibility::vtkPVLightVisibility()
  : Internal(new Internals)
{
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkPVLightVisibility::~vtkPVLightVisibility()
{
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
void vtkPVLightVisibility::AddPointLight(double x, double y, double z, double intensity)
{
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(intensity))
  {
    vtkErrorMacro(<< "A point light needs a finite position and intensity (" << x << ", " << y
                  << ", " << z << "; " << intensity << "): it is not added.");
    return;
  }
  vtkNew<vtkLight> light;
  light->SetPositional(true);
  light->SetConeAngle(180.0); // a point light, not a spot
  light->SetPosition(x, y, z);
  light->SetFocalPoint(x, y, z - 1.0);
  light->SetIntensity(intensity);
  this->Internal->PointLights.emplace_back(light);
  this->AddLight(light);
}

void vtkPVLightVisibility::RemoveAllPointLights()
{
  if (RemoveLights(this->GetLights(), this->Internal->PointLights))
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPVLightVisibility::AddDirectionalLight(double x, double y, double z, double intensity)
{
  const double length = std::sqrt(x * x + y * y + z * z);
  if (!std::isfinite(length) || length == 0.0 || !std::isfinite(intensity))
  {
    vtkErrorMacro(<< "A directional light needs a finite, non-zero direction and a finite"
                     " intensity ("
                  << x << ", " << y << ", " << z << "; " << intensity << "): it is not added.");
    return;
  }
  vtkNew<vtkLight> light;
  light->SetPositional(false);
  light->SetPosition(x / length, y / length, z / length);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  light->SetIntensity(intensity);
  this->Internal->DirectionalLights.emplace_back(light);
  this->AddLight(light);
}

void vtkPVLightVisibility::RemoveAllDirectionalLights()
{
  if (RemoveLights(this->GetLights(), this->Internal->DirectionalLights))
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkPVLightVisibility::GetExchangeBytesSent()
{
  return this->Internal->Exchange.GetBytesSent();
}

vtkIdType vtkPVLightVisibility::GetExchangeBytesReceived()
{
  return this->Internal->Exchange.GetBytesReceived();
}

int vtkPVLightVisibility::GetNumberOfExchanges()
{
  return this->Internal->Exchange.GetNumberOfExchanges();
}

//------------------------------------------------------------------------------
int vtkPVLightVisibility::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* receivers = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* occluders = vtkPolyData::GetData(inputVector[1], 0);
  vtkMultiProcessController* c = this->Controller;
  if (this->ExchangeOccluders && c && c->GetNumberOfProcesses() > 1)
  {
    // Every rank takes part, whatever its input (collective).
    const vtkMTimeType signature = (receivers ? receivers->GetMTime() : 0) * 1000003u +
      (occluders ? occluders->GetMTime() : 0) + reinterpret_cast<uintptr_t>(receivers) * 31u +
      reinterpret_cast<uintptr_t>(occluders);
    this->AdditionalOccluders = this->Internal->Exchange.Exchange(c, signature,
      [&](vtkPolyData* local)
      {
        vtkNew<vtkPoints> points;
        points->SetDataTypeToDouble();
        local->SetPoints(points);
        vtkNew<vtkCellArray> polys, strips;
        local->SetPolys(polys);
        local->SetStrips(strips);
        AppendOwnedSurfaces(receivers, local);
        AppendOwnedSurfaces(occluders, local);
      });
  }
  else
  {
    this->Internal->Exchange.Clear();
    this->AdditionalOccluders = nullptr;
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
void vtkPVLightVisibility::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PointLights: " << this->Internal->PointLights.size() << "\n";
  os << indent << "DirectionalLights: " << this->Internal->DirectionalLights.size() << "\n";
  os << indent << "ExchangeOccluders: " << this->ExchangeOccluders << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "ExchangeBytesSent: " << this->Internal->Exchange.GetBytesSent() << "\n";
  os << indent << "ExchangeBytesReceived: " << this->Internal->Exchange.GetBytesReceived() << "\n";
  os << indent << "NumberOfExchanges: " << this->Internal->Exchange.GetNumberOfExchanges() << "\n";
}
