// SPDX-License-Identifier: BSD-3-Clause
// vtkshade: renders a mesh file to a PNG with vtkVertexNormals and vtkBlinnPhongPass (or, with
// --cpu, or without a display, with the CPU reference renderer).
//
// The steps, one file each: the command line (vtkshadeArguments), reading the mesh
// (vtkshadeLoad), the normals and the scene (vtkshadeScene), --write-irradiance
// (vtkshadeIrradiance), rendering and output (vtkshadeOutput); errors are Failures
// (vtkshadeErrors), printed here as one line.
#include "vtkshadeArguments.h"
#include "vtkshadeErrors.h"
#include "vtkshadeIrradiance.h"
#include "vtkshadeLoad.h"
#include "vtkshadeOutput.h"
#include "vtkshadeScene.h"

#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>

namespace
{
using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

int Run(int argc, char* argv[], vtkshade::CapturingOutputWindow* log)
{
  const vtkshade::Options o = vtkshade::ParseArguments(argc, argv);
  vtkshade::Timings timings;

  auto start = Clock::now();
  const vtkSmartPointer<vtkPolyData> surface = vtkshade::LoadSurface(o.Input, log);
  timings.Load = Seconds(start);

  start = Clock::now();
  const vtkSmartPointer<vtkPolyData> mesh = vtkshade::ComputeNormals(surface, o, log);
  timings.Normals = Seconds(start);

  const vtkshade::Scene scene = vtkshade::BuildScene(mesh, o);
  if (!o.Irradiance.empty())
  {
    vtkshade::WriteIrradiance(scene, o, log);
  }
  vtkshade::Output output(o, log);
  start = Clock::now();
  output.Render(scene.Renderer);
  timings.Render = Seconds(start);
  output.Finish(scene, timings);
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  // VTK's messages are captured: a failure is reported as one line of our own.
  vtkNew<vtkshade::CapturingOutputWindow> log;
  vtkOutputWindow::SetInstance(log);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  int rc = 0;
  try
  {
    rc = Run(argc, argv, log);
  }
  catch (const vtkshade::Failure& f)
  {
    std::cerr << "vtkshade: " << vtkshade::EscapeControl(f.Message) << std::endl;
    rc = f.Code;
  }
  vtkOutputWindow::SetInstance(nullptr);
  return rc;
}
