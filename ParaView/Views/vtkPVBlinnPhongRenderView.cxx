// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVBlinnPhongRenderView.h"

#include "vtkBlinnPhongPass.h"
#include "vtkBlinnPhongSurfaceExchange.h"

#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVDefaultPass.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

vtkStandardNewMacro(vtkPVBlinnPhongRenderView);

//------------------------------------------------------------------------------
vtkPVBlinnPhongRenderView::vtkPVBlinnPhongRenderView()
  : Pass(vtkBlinnPhongPass::New())
  , Exchange(new vtkBlinnPhongSurfaceExchange)
{
  vtkNew<vtkPVDefaultPass> delegate;
  this->Pass->SetDelegatePass(delegate);
  this->SynchronizedRenderers->SetRenderPass(this->Pass);
}

//------------------------------------------------------------------------------
vtkPVBlinnPhongRenderView::~vtkPVBlinnPhongRenderView()
{
  this->Pass->Delete();
}

//------------------------------------------------------------------------------
void vtkPVBlinnPhongRenderView::SetShadingFrequency(int frequency)
{
  this->Pass->SetFrequency(frequency); // out of range: the pass's error, no change
}

int vtkPVBlinnPhongRenderView::GetShadingFrequency()
{
  return this->Pass->GetFrequency();
}

//------------------------------------------------------------------------------
void vtkPVBlinnPhongRenderView::SetBlinnPhongShadows(int shadows)
{
  if (this->BlinnPhongShadows != (shadows != 0))
  {
    this->BlinnPhongShadows = shadows != 0;
    this->GetRenderer()->SetUseShadows(this->BlinnPhongShadows);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkPVBlinnPhongRenderView::SetAmbientOcclusionSamples(int samples)
{
  this->Pass->SetAmbientOcclusionSamples(samples);
}

int vtkPVBlinnPhongRenderView::GetAmbientOcclusionSamples()
{
  return this->Pass->GetAmbientOcclusionSamples();
}

void vtkPVBlinnPhongRenderView::SetAmbientOcclusionDistance(double distance)
{
  this->Pass->SetAmbientOcclusionDistance(distance);
}

double vtkPVBlinnPhongRenderView::GetAmbientOcclusionDistance()
{
  return this->Pass->GetAmbientOcclusionDistance();
}

//------------------------------------------------------------------------------
vtkBlinnPhongPass* vtkPVBlinnPhongRenderView::GetBlinnPhongPass()
{
  return this->Pass;
}

vtkIdType vtkPVBlinnPhongRenderView::GetExchangeBytesSent()
{
  return this->Exchange->GetBytesSent();
}

vtkIdType vtkPVBlinnPhongRenderView::GetExchangeBytesReceived()
{
  return this->Exchange->GetBytesReceived();
}

int vtkPVBlinnPhongRenderView::GetNumberOfExchanges()
{
  return this->Exchange->GetNumberOfExchanges();
}

//------------------------------------------------------------------------------
void vtkPVBlinnPhongRenderView::AboutToRenderOnLocalProcess(bool interactive)
{
  this->Superclass::AboutToRenderOnLocalProcess(interactive);
  vtkRenderer* ren = this->GetRenderer();
  ren->SetUseShadows(this->BlinnPhongShadows); // ParaView's OSPRay toggles reset it
  // The flags are the same on every rank, so either all exchange or none does.
  const bool distributed = interactive ? this->GetUseDistributedRenderingForLODRender()
                                       : this->GetUseDistributedRenderingForRender();
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool rays = this->BlinnPhongShadows || this->Pass->GetAmbientOcclusionSamples() > 0;
  if (this->ExchangeSurfaces && distributed && rays && controller &&
    controller->GetNumberOfProcesses() > 1)
  {
    this->Pass->SetOccluders(this->Exchange->Exchange(controller, ren));
  }
  else
  {
    this->Exchange->Clear();
    this->Pass->SetOccluders(nullptr);
  }
}

//------------------------------------------------------------------------------
void vtkPVBlinnPhongRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BlinnPhongShadows: " << this->BlinnPhongShadows << "\n";
  os << indent << "ExchangeSurfaces: " << this->ExchangeSurfaces << "\n";
  os << indent << "NumberOfExchanges: " << this->Exchange->GetNumberOfExchanges() << "\n";
  os << indent << "ExchangeBytesSent: " << this->Exchange->GetBytesSent() << "\n";
  os << indent << "ExchangeBytesReceived: " << this->Exchange->GetBytesReceived() << "\n";
  os << indent << "BlinnPhongPass:\n";
  this->Pass->PrintSelf(os, indent.GetNextIndent());
}
