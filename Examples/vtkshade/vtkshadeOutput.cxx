// SPDX-License-Identifier: BSD-3-Clause
// See vtkshadeOutput.h.
#include "vtkshadeOutput.h"

#include "vtkShadingDisplay.h"
#include "vtkshadeErrors.h"
#include "vtkshadeScene.h"

#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkShadingReferenceRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <iostream>
#include <string>

namespace vtkshade
{
namespace
{

void WritePNG(vtkImageData* image, const std::string& path, CapturingOutputWindow* log)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  log->Clear();
  writer->Write();
  if (!log->Errors.empty() || writer->GetErrorCode() != 0)
  {
    Fail("cannot write '" + path + "'" + (log->Errors.empty() ? "" : ": " + log->Errors.front()));
  }
}

} // namespace

Output::DisplayConnection::~DisplayConnection()
{
  CloseDisplay(this->Display);
}

Output::Output(const Options& o, CapturingOutputWindow* log)
  : O(o)
  , Log(log)
{
  std::string note;
  if (!o.CPU)
  {
    this->Connection.Display = OpenDisplay();
    if (!this->Connection.Display)
    {
      note = "no X display, using the CPU reference renderer";
    }
  }
  if (o.Interactive && !this->Connection.Display)
  {
    if (o.Output.empty())
    {
      Fail("--interactive needs an X display and the GPU pass (not --cpu)");
    }
    note += std::string(note.empty() ? "" : "; ") + "--interactive ignored (no window)";
  }
  if (!o.Quiet && !note.empty())
  {
    std::cout << "note: " << note << "\n";
  }
}

void Output::Render(vtkRenderer* renderer)
{
  if (this->Connection.Display)
  {
    this->RenderGPU(renderer);
  }
  else
  {
    this->RenderCPU(renderer);
  }
}

void Output::RenderGPU(vtkRenderer* renderer)
{
  this->Pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
  this->Pass->SetFrequency(this->O.Frequency);
  this->Pass->SetAmbientOcclusionSamples(this->O.AOSamples);
  renderer->SetPass(this->Pass);
  this->Window->SetMultiSamples(0);
  this->Window->SetSize(this->O.Width, this->O.Height);
  this->Window->SetWindowName("vtkshade");
  this->Window->SetOffScreenRendering(this->O.Interactive ? 0 : 1);
  this->Window->AddRenderer(renderer);
  this->Log->Clear();
  this->Window->Render();
  if (!this->Log->Errors.empty())
  {
    Fail("rendering failed: " + this->Log->Errors.front());
  }
  if (!this->O.Output.empty())
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    UpdateOrFail(grab, this->Log, "cannot read the rendered image");
    this->Image->DeepCopy(grab->GetOutput());
  }
}

void Output::RenderCPU(vtkRenderer* renderer)
{
  this->Engine = "cpu";
  vtkNew<vtkShadingReferenceRenderer> reference;
  reference->SetFrequency(this->O.Frequency);
  reference->SetAmbientOcclusionSamples(this->O.AOSamples);
  this->Log->Clear();
  if (!reference->Render(renderer, this->O.Width, this->O.Height, this->Image) ||
    !this->Log->Errors.empty())
  {
    Fail("rendering failed" + (this->Log->Errors.empty() ? "" : ": " + this->Log->Errors.front()));
  }
}

void Output::Finish(const Scene& scene, const Timings& timings)
{
  if (!this->O.Output.empty())
  {
    WritePNG(this->Image, this->O.Output, this->Log);
  }
  if (!this->O.Quiet)
  {
    this->PrintSummary(scene, timings);
  }
  if (this->O.Interactive && this->Connection.Display)
  {
    this->Interact();
  }
  scene.Renderer->SetPass(nullptr);
  this->Pass->ReleaseGraphicsResources(this->Window);
}

void Output::PrintSummary(const Scene& scene, const Timings& timings) const
{
  const Options& o = this->O;
  std::cout << "mesh: " << scene.Mesh->GetNumberOfPoints() << " points, "
            << scene.Mesh->GetNumberOfPolys()
            << " triangles; normals: " << WeightingName(o.Weighting)
            << "; frequency: " << FrequencyName(o.Frequency) << "; " << scene.Lights.size()
            << (o.Lights.empty() ? " default lights" : " lights") << (o.Shadows ? "; shadows" : "")
            << (o.AOSamples > 0 ? "; AO " + std::to_string(o.AOSamples) + " rays" : "")
            << (scene.Ground ? "; ground" : "") << "\n";
  char line[160];
  std::snprintf(line, sizeof(line), "time: load %.3f s, normals %.3f s, render %.3f s (%s, %dx%d)",
    timings.Load, timings.Normals, timings.Render, this->Engine, o.Width, o.Height);
  std::cout << line << "\n";
  if (!o.Output.empty())
  {
    std::cout << "wrote " << o.Output << "\n";
  }
}

void Output::Interact()
{
  std::cout.flush();
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);
  interactor->SetRenderWindow(this->Window);
  interactor->Initialize();
  this->Window->Render();
  interactor->Start();
}

} // namespace vtkshade
