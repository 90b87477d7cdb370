// SPDX-License-Identifier: BSD-3-Clause
/**
 * vtkshading-bench-pass: frame time of vtkBlinnPhongPass at each frequency (Face, Vertex,
 * Fragment) against stock VTK rendering of the same scene (vtkProperty interpolation Flat,
 * Gouraud and Phong, no render pass), in one process.
 *
 * Three shapes (issue 14): 1920x1080 with ~1 M triangles, 256x256 with ~1 M triangles (vertex
 * bound) and 1920x1080 with ~10 k triangles (fragment bound). Scene: an offscreen window (no
 * multisampling), a vtkSphereSource (theta 1000 x phi 500, ~1 M triangles; theta 100 x phi 51,
 * ~10 k) with point normals from vtkVertexNormals, a specular material, four positional scene
 * lights (point lights, VTK attenuation), the camera framing the sphere (ResetCamera). The pass
 * uses SetFalloffToVTKAttenuation, so that both renderers evaluate the same light attenuation.
 *
 * One window per configuration, and stock Phong twice (the A/A control: the baseline against
 * itself). After 3 warm-up frames each (the first compiles the shaders), each run times F
 * rounds, and every round renders each configuration once (interleaved frame by frame, so that
 * drifting load hits all alike); a frame = Render() + vtkRenderWindow::WaitForCompletion()
 * (glFinish). Per run, a ratio = median frame time / median of its baseline in that run: Face
 * against stock Flat, Vertex and Fragment against stock Phong, A/A = the second stock Phong
 * window against the first. Reported per shape: each configuration's median and min over all
 * rounds, and each ratio's median over the runs with its min and max.
 *
 * Usage: vtkshading-bench-pass [--quick] [--runs R] [--frames F] [--shape WxH:TRIS]... [--only K]
 *   [--draw-back-faces]
 *   --quick: small shapes, 1 run of 2 rounds (the CTest smoke test). Run under xvfb-run -a.
 *   --shape: replaces the default shapes, e.g. --shape 1920x1080:1000000 (TRIS picks the
 *   sphere resolution: ~1 M -> 1000 x 500, else t x (t/2 + 1), about t^2 triangles).
 *   --only K: renders configuration K (0..6, in the table's order) alone for F frames, no
 *   ratios: for a profiler (perf record).
 *   --draw-back-faces: the pass with SkipHiddenBackFaces off (what the shaders alone give).
 * The table also prints, per pass configuration, the back faces its last frame did not draw.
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
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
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

// The configurations, in this order (the ratios below index them).
enum ConfigIndex
{
  StockPhong,
  StockPhongAA,
  StockGouraud,
  StockFlat,
  PassFace,
  PassVertex,
  PassFragment,
  NumberOfConfigs
};

const Config kConfigs[NumberOfConfigs] = {
  { "stock VTK, Phong", VTK_PHONG, -1 },
  { "stock VTK, Phong (A/A copy)", VTK_PHONG, -1 },
  { "stock VTK, Gouraud", VTK_GOURAUD, -1 },
  { "stock VTK, Flat", VTK_FLAT, -1 },
  { "vtkBlinnPhongPass Face", VTK_PHONG, vtkBlinnPhongPass::FACE },
  { "vtkBlinnPhongPass Vertex", VTK_PHONG, vtkBlinnPhongPass::VERTEX },
  { "vtkBlinnPhongPass Fragment", VTK_PHONG, vtkBlinnPhongPass::FRAGMENT },
};

// A ratio: candidate against baseline, with the target of issue 14.
struct Ratio
{
  const char* Name;
  int Candidate, Baseline;
  double Target;
};
const Ratio kRatios[] = {
  { "A/A  stock Phong / stock Phong", StockPhongAA, StockPhong, 0.0 },
  { "Face / stock Flat", PassFace, StockFlat, 1.00 },
  { "Vertex / stock Phong", PassVertex, StockPhong, 0.85 },
  { "Fragment / stock Phong", PassFragment, StockPhong, 0.95 },
};

struct Shape
{
  int Width, Height;
  int Theta, Phi; // sphere resolution
};

// The sphere resolution for about `triangles` triangles (2 theta (phi - 2) + 2 theta of them).
Shape MakeShape(int width, int height, long triangles)
{
  if (triangles >= 900000 && triangles <= 1100000)
  {
    return { width, height, 1000, 500 };
  }
  const int t =
    std::max(3, static_cast<int>(std::lround(std::sqrt(static_cast<double>(triangles)))));
  return { width, height, t, std::max(3, t / 2 + 1) };
}
}

// One configuration's window: its own mapper and actor on the shared mesh, lights and camera.
struct View
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkBlinnPhongPass> Pass; // null for stock VTK
};

bool SkipBackFaces = true; // --draw-back-faces: false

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
  // Four positional scene lights (point lights: cone angle 180).
  const double positions[4][3] = { { 2.5, 2.0, 3.0 }, { -3.0, 1.0, 2.5 }, { 0.5, -2.5, 3.5 },
    { -1.0, 3.0, 2.0 } };
  const double colours[4][3] = { { 1.0, 0.95, 0.9 }, { 0.6, 0.7, 1.0 }, { 1.0, 0.8, 0.6 },
    { 1.0, 1.0, 1.0 } };
  for (int l = 0; l < 4; ++l)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(180.0);
    light->SetPosition(positions[l][0], positions[l][1], positions[l][2]);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    light->SetColor(colours[l][0], colours[l][1], colours[l][2]);
    light->SetAttenuationValues(1.0, 0.05, 0.02);
    light->SetIntensity(l < 3 ? 0.8 : 0.5);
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
    v.Pass->SetSkipHiddenBackFaces(SkipBackFaces);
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

vtkSmartPointer<vtkPolyData> SphereMesh(const Shape& shape)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(shape.Theta);
  sphere->SetPhiResolution(shape.Phi);
  sphere->SetRadius(1.0);
  sphere->GenerateNormalsOff();
  vtkNew<vtkVertexNormals> normals;
  normals->SetInputConnection(sphere->GetOutputPort());
  normals->Update();
  return normals->GetOutput();
}

double FrameMs(vtkRenderWindow* window)
{
  const auto t0 = Clock::now();
  window->Render();
  window->WaitForCompletion();
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The table of one shape, and the checks (the centre pixel is lit, the pass rewrote shaders).
bool Report(std::vector<View>& views, const std::vector<std::vector<double>>& all,
  const std::vector<std::vector<double>>& ratios, const Shape& shape)
{
  std::printf("\n| %-28s | %10s | %10s |\n", "configuration", "median ms", "min ms");
  std::printf("|%s|%s|%s|\n", std::string(30, '-').c_str(), std::string(12, '-').c_str(),
    std::string(12, '-').c_str());
  bool ok = true;
  vtkIdType rewrites = 0;
  vtkNew<vtkUnsignedCharArray> pixel;
  for (size_t k = 0; k < views.size(); ++k)
  {
    std::printf("| %-28s | %10.2f | %10.2f |\n", kConfigs[k].Name.c_str(),
      vtkShadingExamples::Median(all[k]), *std::min_element(all[k].begin(), all[k].end()));
    views[k].Window->GetPixelData(
      shape.Width / 2, shape.Height / 2, shape.Width / 2, shape.Height / 2, 0, pixel, 0);
    const unsigned char* px = pixel->GetPointer(0);
    if (!(px[0] > 30 || px[1] > 30 || px[2] > 30))
    {
      std::fprintf(stderr, "error: %s: the centre pixel is black\n", kConfigs[k].Name.c_str());
      ok = false;
    }
    rewrites += views[k].Pass ? views[k].Pass->GetNumberOfShaderBuilds() : 0;
  }
  std::printf("\nback faces not drawn in the last frame:");
  for (size_t k = 0; k < views.size(); ++k)
  {
    if (views[k].Pass)
    {
      std::printf(" %s %lld;", kConfigs[k].Name.c_str(),
        static_cast<long long>(views[k].Pass->GetNumberOfSkippedBackFacesLastFrame()));
    }
  }
  std::printf("\n");
  std::printf("\n| %-32s | %8s | %8s | %8s | %7s |\n", "ratio (per run: median/median)", "median",
    "min", "max", "target");
  std::printf("|%s|%s|%s|%s|%s|\n", std::string(34, '-').c_str(), std::string(10, '-').c_str(),
    std::string(10, '-').c_str(), std::string(10, '-').c_str(), std::string(9, '-').c_str());
  for (size_t q = 0; q < ratios.size(); ++q)
  {
    const auto mm = std::minmax_element(ratios[q].begin(), ratios[q].end());
    char target[16] = "(1)";
    if (kRatios[q].Target > 0.0)
    {
      std::snprintf(target, sizeof(target), "<= %.2f", kRatios[q].Target);
    }
    std::printf("| %-32s | %8.3f | %8.3f | %8.3f | %7s |\n", kRatios[q].Name,
      vtkShadingExamples::Median(ratios[q]), *mm.first, *mm.second, target);
  }
  std::printf("(< 1: the pass is faster; shader rewrites by the pass: %lld; load average after: "
              "%s)\n\n",
    static_cast<long long>(rewrites), LoadAverage().c_str());
  std::fflush(stdout);
  if (rewrites < 1)
  {
    std::fprintf(stderr, "error: the pass rewrote no shader\n");
    ok = false;
  }
  for (View& v : views)
  {
    v.Window->Finalize();
  }
  return ok;
}

// --only K: renders configuration K alone, F frames (for a profiler), and prints its median.
bool ProfileOne(View& v, int k, int frames)
{
  std::vector<double> t;
  for (int f = 0; f < frames; ++f)
  {
    t.push_back(FrameMs(v.Window));
  }
  std::printf("%s alone: median %.2f ms over %d frames\n", kConfigs[k].Name.c_str(),
    vtkShadingExamples::Median(t), frames);
  v.Window->Finalize();
  return true;
}

// One shape: the windows, the interleaved runs, the table. Returns false on a failed check.
bool BenchShape(const Shape& shape, int runs, int frames, int only, bool& printedRenderer)
{
  vtkSmartPointer<vtkPolyData> mesh = SphereMesh(shape);
  if (!mesh->GetPointData()->GetNormals())
  {
    std::fprintf(stderr, "vtkVertexNormals produced no point normals\n");
    return false;
  }
  std::vector<View> views;
  for (int k = 0; k < NumberOfConfigs; ++k)
  {
    if (only < 0 || only == k)
    {
      views.push_back(MakeView(mesh, shape.Width, shape.Height, kConfigs[k]));
    }
  }
  if (!printedRenderer)
  {
    std::printf("%s\n\n", RendererString(views[0].Window).c_str());
    printedRenderer = true;
  }
  std::printf("## %dx%d, %lld triangles (sphere %dx%d, %lld points), 4 positional lights\n",
    shape.Width, shape.Height, static_cast<long long>(mesh->GetNumberOfPolys()), shape.Theta,
    shape.Phi, static_cast<long long>(mesh->GetNumberOfPoints()));
  std::printf("load average before: %s\n", LoadAverage().c_str());
  std::fflush(stdout);
  if (only >= 0)
  {
    return ProfileOne(views[0], only, frames);
  }
  const int warmup = 3;
  for (View& v : views)
  {
    for (int f = 0; f < warmup; ++f)
    {
      FrameMs(v.Window);
    }
  }
  std::vector<std::vector<double>> all(views.size());
  std::vector<std::vector<double>> ratios(std::size(kRatios));
  for (int r = 0; r < runs; ++r)
  {
    std::vector<std::vector<double>> times(views.size());
    for (int f = 0; f < frames; ++f)
    {
      for (size_t k = 0; k < views.size(); ++k)
      {
        times[k].push_back(FrameMs(views[k].Window));
      }
    }
    for (size_t k = 0; k < views.size(); ++k)
    {
      all[k].insert(all[k].end(), times[k].begin(), times[k].end());
    }
    for (size_t q = 0; q < std::size(kRatios); ++q)
    {
      ratios[q].push_back(vtkShadingExamples::Median(times[kRatios[q].Candidate]) /
        vtkShadingExamples::Median(times[kRatios[q].Baseline]));
    }
  }
  return Report(views, all, ratios, shape);
}

int main(int argc, char* argv[])
{
  bool quick = false;
  int runs = 3, frames = 7, only = -1;
  bool runsSet = false, framesSet = false;
  std::vector<Shape> shapes;
  for (int i = 1; i < argc; ++i)
  {
    int w = 0, h = 0;
    long tris = 0;
    if (!std::strcmp(argv[i], "--quick"))
    {
      quick = true;
    }
    else if (!std::strcmp(argv[i], "--shape") && i + 1 < argc)
    {
      if (std::sscanf(argv[++i], "%dx%d:%ld", &w, &h, &tris) != 3 || w < 1 || h < 1 || tris < 8)
      {
        std::fprintf(stderr, "--shape expects WxH:TRIANGLES, e.g. 1920x1080:1000000\n");
        return 2;
      }
      shapes.push_back(MakeShape(w, h, tris));
    }
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc)
    {
      only = std::atoi(argv[++i]);
      if (only < 0 || only >= NumberOfConfigs)
      {
        std::fprintf(stderr, "--only expects 0..%d\n", NumberOfConfigs - 1);
        return 2;
      }
    }
    else if (!std::strcmp(argv[i], "--draw-back-faces"))
    {
      SkipBackFaces = false;
    }
    else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
    {
      runs = std::max(1, std::atoi(argv[++i]));
      runsSet = true;
    }
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
    {
      frames = std::max(1, std::atoi(argv[++i]));
      framesSet = true;
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--quick] [--runs R] [--frames F] [--shape WxH:TRIANGLES]... [--only K] "
        "[--draw-back-faces]\n",
        argv[0]);
      return 2;
    }
  }
  if (shapes.empty())
  {
    shapes = quick ? std::vector<Shape>{ MakeShape(640, 360, 100000), MakeShape(128, 128, 100000),
      MakeShape(640, 360, 2000) }
                   : std::vector<Shape>{ MakeShape(1920, 1080, 1000000),
                       MakeShape(256, 256, 1000000), MakeShape(1920, 1080, 10000) };
  }
  runs = quick && !runsSet ? 1 : runs;
  frames = quick && !framesSet ? 2 : frames;

  // Xvfb resets when its last client disconnects: hold one connection for the whole run.
  void* display = vtkshade::OpenDisplay();
  if (!display)
  {
    std::fprintf(stderr, "no X display (run under xvfb-run -a)\n");
    return 1;
  }
  std::printf("vtkshading-bench-pass\n");
  std::printf("CPU: %s\n", vtkShadingExamples::CPUModel().c_str());
  std::printf("offscreen windows, no MSAA; %d runs x %d interleaved rounds per shape, 3 warm-up "
              "frames; frame = Render() + WaitForCompletion() (glFinish); hidden back faces %s\n",
    runs, frames, SkipBackFaces ? "skipped" : "drawn (--draw-back-faces)");
  bool ok = true, printedRenderer = false;
  for (const Shape& shape : shapes)
  {
    ok = BenchShape(shape, runs, frames, only, printedRenderer) && ok;
  }
  vtkshade::CloseDisplay(display);
  return ok ? 0 : 1;
}
