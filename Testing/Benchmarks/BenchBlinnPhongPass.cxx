// SPDX-License-Identifier: BSD-3-Clause
/**
 * vtkshading-bench-pass: frame time of vtkBlinnPhongPass at each frequency (Face, Vertex,
 * Fragment) against stock VTK rendering of the same scene (vtkProperty interpolation Phong,
 * Gouraud and Flat, no render pass), in one run and one render window.
 *
 * Scene: an offscreen window (1920x1080, no multisampling), a vtkSphereSource at theta 1000,
 * phi 500 (~1 M triangles) with point normals from vtkVertexNormals, a specular material, three
 * positional scene lights (point lights, VTK attenuation) and one directional light, the camera
 * framing the sphere (ResetCamera). The pass uses SetFalloffToVTKAttenuation, so that both
 * renderers evaluate the same light attenuation.
 *
 * For each configuration: 3 warm-up frames (the first compiles the shaders), then N timed
 * frames, each = Render() followed by vtkRenderWindow::WaitForCompletion() (glFinish in
 * vtkOpenGLRenderWindow). Reported: median and min in ms, and the ratio of the median to the
 * median of stock Phong measured in the same run.
 *
 * Usage: vtkshading-bench-pass [--quick] [--size WxH] [--frames N]
 *   --quick: ~100 k triangles, 640x360, 3 frames (the CTest smoke test). Run under xvfb-run -a.
 */
#include "vtkBlinnPhongPass.h"
#include "vtkShadingDisplay.h"
#include "vtkShadingTiming.h"
#include "vtkVertexNormals.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using Clock = std::chrono::steady_clock;

std::string LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

std::string RendererString(vtkRenderWindow* window)
{
  std::istringstream caps(window->ReportCapabilities());
  std::string line;
  while (std::getline(caps, line))
  {
    if (line.find("OpenGL renderer string:") != std::string::npos)
    {
      return line;
    }
  }
  return "OpenGL renderer string: (not reported)";
}

struct Config
{
  std::string Name;
  int Interpolation; // stock VTK: VTK_FLAT / VTK_GOURAUD / VTK_PHONG
  int Frequency;     // -1: stock VTK (no render pass), else vtkBlinnPhongPass::FrequencyType
};

struct Row
{
  std::string Name;
  double MedianMs, MinMs;
  bool Lit; // the centre pixel of the last frame is not black
};
}

// One configuration's window: its own mapper and actor on the shared mesh, lights and camera.
struct View
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkBlinnPhongPass> Pass; // null for stock VTK
};

View MakeView(vtkPolyData* mesh, int width, int height, const Config& c)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(0.8, 0.5, 0.3);
  property->SetAmbient(0.1);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.6);
  property->SetSpecularColor(1.0, 1.0, 1.0);
  property->SetSpecularPower(40.0);
  property->SetInterpolation(c.Interpolation);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.1, 0.1, 0.12);
  renderer->SetAmbient(0.2, 0.2, 0.2);
  // Three positional scene lights (point lights: cone angle 180) and one directional light.
  const double positions[3][3] = { { 2.5, 2.0, 3.0 }, { -3.0, 1.0, 2.5 }, { 0.5, -2.5, 3.5 } };
  const double colours[3][3] = { { 1.0, 0.95, 0.9 }, { 0.6, 0.7, 1.0 }, { 1.0, 0.8, 0.6 } };
  for (int l = 0; l < 3; ++l)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(180.0);
    light->SetPosition(positions[l][0], positions[l][1], positions[l][2]);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    light->SetColor(colours[l][0], colours[l][1], colours[l][2]);
    light->SetAttenuationValues(1.0, 0.05, 0.02);
    light->SetIntensity(0.8);
    renderer->AddLight(light);
  }
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(false);
    light->SetPosition(-1.0, 3.0, 2.0);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    light->SetIntensity(0.5);
    renderer->AddLight(light);
  }
  renderer->GetActiveCamera()->SetPosition(0.0, 0.0, 5.0);
  renderer->GetActiveCamera()->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->GetActiveCamera()->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCamera();
  View v;
  if (c.Frequency >= 0)
  {
    v.Pass = vtkSmartPointer<vtkBlinnPhongPass>::New();
    v.Pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
    // Same falloff as stock VTK: 1/(c0 + c1 r + c2 r^2).
    v.Pass->SetFalloffToVTKAttenuation();
    v.Pass->SetFrequency(c.Frequency);
    renderer->SetPass(v.Pass);
  }
  v.Window = vtkSmartPointer<vtkRenderWindow>::New();
  v.Window->SetOffScreenRendering(1);
  v.Window->SetMultiSamples(0);
  v.Window->SetSize(width, height);
  v.Window->AddRenderer(renderer);
  v.Window->Render();
  return v;
}

int main(int argc, char* argv[])
{
  bool quick = false;
  int width = 1920, height = 1080, frames = 15;
  bool sizeSet = false, framesSet = false;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
    {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width < 1 || height < 1)
      {
        std::fprintf(stderr, "--size expects WxH, e.g. 1920x1080\n");
        return 2;
      }
      sizeSet = true;
    }
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
      framesSet = true;
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--quick] [--size WxH] [--frames N]\n", argv[0]);
      return 2;
    }
  }
  if (quick)
  {
    if (!sizeSet)
    {
      width = 640;
      height = 360;
    }
    if (!framesSet)
    {
      frames = 3;
    }
  }
  const int warmup = 3;

  // Xvfb resets when its last client disconnects: hold one connection for the whole run.
  void* display = vtkshade::OpenDisplay();
  if (!display)
  {
    std::fprintf(stderr, "no X display (run under xvfb-run -a)\n");
    return 1;
  }

  // The mesh: ~1 M triangles (quick: ~100 k), point normals from vtkVertexNormals.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(quick ? 316 : 1000);
  sphere->SetPhiResolution(quick ? 160 : 500);
  sphere->SetRadius(1.0);
  sphere->GenerateNormalsOff();
  vtkNew<vtkVertexNormals> normals;
  normals->SetInputConnection(sphere->GetOutputPort());
  normals->Update();
  vtkPolyData* mesh = normals->GetOutput();
  if (!mesh->GetPointData()->GetNormals())
  {
    std::fprintf(stderr, "vtkVertexNormals produced no point normals\n");
    vtkshade::CloseDisplay(display);
    return 1;
  }

  const std::vector<Config> configs = {
    { "stock VTK, Phong", VTK_PHONG, -1 },
    { "stock VTK, Gouraud", VTK_GOURAUD, -1 },
    { "stock VTK, Flat", VTK_FLAT, -1 },
    { "vtkBlinnPhongPass Face", VTK_PHONG, vtkBlinnPhongPass::FACE },
    { "vtkBlinnPhongPass Vertex", VTK_PHONG, vtkBlinnPhongPass::VERTEX },
    { "vtkBlinnPhongPass Fragment", VTK_PHONG, vtkBlinnPhongPass::FRAGMENT },
  };
  // One window per configuration (same mesh, lights and camera), timed round-robin: every round
  // renders each configuration once, so drifting machine load hits all of them alike.
  std::vector<View> views;
  for (const Config& c : configs)
  {
    views.push_back(MakeView(mesh, width, height, c));
  }
  vtkBlinnPhongPass* pass = views[3].Pass;

  std::printf("vtkshading-bench-pass\n");
  std::printf("CPU: %s\n", vtkShadingExamples::CPUModel().c_str());
  std::printf("%s\n", RendererString(views[0].Window).c_str());
  std::printf("load average at start: %s\n", LoadAverage().c_str());
  std::printf("window %dx%d offscreen, no MSAA; mesh %lld points, %lld triangles (sphere %dx%d, "
              "vtkVertexNormals point normals); lights: 3 positional + 1 directional\n",
    width, height, static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(mesh->GetNumberOfPolys()), sphere->GetThetaResolution(),
    sphere->GetPhiResolution());
  std::printf("%d warm-up frames, then %d rounds of one timed frame per configuration; frame = "
              "Render() + WaitForCompletion() (glFinish)\n",
    warmup, frames);
  std::fflush(stdout);

  for (View& v : views)
  {
    for (int f = 0; f < warmup; ++f)
    {
      v.Window->Render();
      v.Window->WaitForCompletion();
    }
  }
  std::vector<std::vector<double>> times(views.size());
  for (int f = 0; f < frames; ++f)
  {
    for (size_t k = 0; k < views.size(); ++k)
    {
      const auto t0 = Clock::now();
      views[k].Window->Render();
      views[k].Window->WaitForCompletion();
      times[k].push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
  }
  std::vector<Row> rows;
  vtkNew<vtkUnsignedCharArray> pixel;
  vtkIdType rewrites = 0;
  for (size_t k = 0; k < views.size(); ++k)
  {
    views[k].Window->GetPixelData(width / 2, height / 2, width / 2, height / 2, 0, pixel, 0);
    const unsigned char* px = pixel->GetPointer(0);
    const bool lit = px[0] > 30 || px[1] > 30 || px[2] > 30;
    rows.push_back({ configs[k].Name, vtkShadingExamples::Median(times[k]),
      *std::min_element(times[k].begin(), times[k].end()), lit });
    rewrites += views[k].Pass ? views[k].Pass->GetNumberOfShaderBuilds() : 0;
  }

  const double base = rows[0].MedianMs;
  std::printf(
    "\n| %-28s | %10s | %10s | %9s |\n", "configuration", "median ms", "min ms", "x Phong");
  std::printf("|%s|%s|%s|%s|\n", std::string(30, '-').c_str(), std::string(12, '-').c_str(),
    std::string(12, '-').c_str(), std::string(11, '-').c_str());
  for (const Row& r : rows)
  {
    std::printf("| %-28s | %10.2f | %10.2f | %9.2f |\n", r.Name.c_str(), r.MedianMs, r.MinMs,
      r.MedianMs / base);
  }
  std::printf("('x Phong' = median / median of stock VTK Phong in this run; > 1 is slower)\n");
  std::printf("shader rewrites by the pass: %lld\n", static_cast<long long>(rewrites));
  std::printf("load average at end: %s\n", LoadAverage().c_str());

  int status = 0;
  for (const Row& r : rows)
  {
    if (!r.Lit)
    {
      std::fprintf(stderr, "error: %s: the centre pixel is black\n", r.Name.c_str());
      status = 1;
    }
  }
  (void)pass;
  if (rewrites < 1)
  {
    std::fprintf(stderr, "error: the pass rewrote no shader\n");
    status = 1;
  }
  for (View& v : views)
  {
    v.Window->Finalize();
  }
  vtkshade::CloseDisplay(display);
  return status;
}
