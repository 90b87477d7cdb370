// SPDX-License-Identifier: BSD-3-Clause
/**
 * vtkshading-bench-cache: what shadows cost vtkBlinnPhongPass during a camera orbit, with the
 * visibility cache (issue 12's measurement).
 *
 * Scene: an offscreen window (1920x1080, no multisampling), a vtkSphereSource at theta 280,
 * phi 140 (~78 k triangles, point normals) over a ground square, two positional scene lights;
 * the camera orbits 1 degree a frame (Azimuth on the same starting camera in every window).
 *
 * For each frequency, three windows of the same scene render interleaved, round by round, in
 * one run: A (no shadows), S (shadows, the cache on) and A' (no shadows again: the A/A
 * control), in an order that rotates each round. Each frame = Render() + WaitForCompletion(). After
 * 3 warm-up rounds, N timed rounds; per run: the median frame of each window and the ratios S/A and
 * A'/A, and the median of the same ratios taken round by round ("paired": each frame against
 * the plain frame of its own round, less sensitive to drift). Repeated for R runs; the summary
 * gives the median ratio over the runs and its min..max
 * spread, the rays per shadowed frame (median) and the cached points, and the load average (the
 * machine may be shared).
 *
 * Usage: vtkshading-bench-cache [--quick] [--size WxH] [--rounds N] [--runs R] [--only FREQ]
 *                              [--no-raster] [--no-culling]
 *   --only face|vertex|fragment: that frequency alone (e.g. to profile it).
 *   --no-raster: Fragment points from CPU primary rays (SetRasterShadingPoints(0)), as before
 *   the rasterizer gave them.
 *   --no-culling: every shadow ray cast (SetShadowCulling(0)), as before shadow culling.
 *   --quick: 320x180, theta 40, 2 rounds, 1 run (the CTest smoke test). Run under xvfb-run -a.
 */
#include "vtkBlinnPhongPass.h"
#include "vtkShadingDisplay.h"
#include "vtkShadingTiming.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

using vtkShadingExamples::Median;
using vtkShadingExamples::TimeMs;

namespace
{
std::string LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

struct Options
{
  int W = 1920, H = 1080, Theta = 280, Rounds = 20, Runs = 3;
  int Only = -1; // a frequency, or -1: all
  bool Raster = true;
  bool Culling = true;
};

// One window of the benchmark scene with its own pass (and so its own cache).
struct View
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkBlinnPhongPass> Pass;

  View(const Options& o, int frequency, bool shadows)
  {
    this->Pass->SetRasterShadingPoints(o.Raster);
    this->Pass->SetShadowCulling(o.Culling);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(o.Theta);
    sphere->SetPhiResolution(o.Theta / 2);
    sphere->SetCenter(0.0, 0.0, 1.1);
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-3.0, -3.0, 0.0);
    plane->SetPoint1(3.0, -3.0, 0.0);
    plane->SetPoint2(-3.0, 3.0, 0.0);
    plane->SetResolution(10, 10);
    for (vtkAlgorithm* source :
      { static_cast<vtkAlgorithm*>(sphere), static_cast<vtkAlgorithm*>(plane) })
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(source->GetOutputPort());
      mapper->ScalarVisibilityOff();
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(0.8, 0.6, 0.4);
      actor->GetProperty()->SetSpecular(0.3);
      actor->GetProperty()->SetSpecularPower(30.0);
      this->Renderer->AddActor(actor);
    }
    const double positions[2][3] = { { 3.0, 2.0, 5.0 }, { -3.5, 1.0, 4.0 } };
    for (const auto& p : positions)
    {
      vtkNew<vtkLight> light;
      light->SetLightTypeToSceneLight();
      light->SetPositional(true);
      light->SetConeAngle(180.0);
      light->SetPosition(p[0], p[1], p[2]);
      light->SetIntensity(20.0);
      this->Renderer->AddLight(light);
    }
    this->Renderer->AutomaticLightCreationOff();
    this->Renderer->SetUseShadows(shadows);
    this->Pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
    this->Pass->SetFrequency(frequency);
    this->Renderer->SetPass(this->Pass);
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->SetPosition(0.0, -7.0, 4.5);
    cam->SetFocalPoint(0.0, 0.0, 0.8);
    cam->SetViewUp(0.0, 0.0, 1.0);
    cam->SetClippingRange(1.0, 30.0);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(o.W, o.H);
    this->Window->AddRenderer(this->Renderer);
  }

  double Frame()
  {
    this->Renderer->GetActiveCamera()->Azimuth(1.0);
    return TimeMs(
      [this]
      {
        this->Window->Render();
        this->Window->WaitForCompletion();
      });
  }
};

bool Parse(int argc, char** argv, Options& o)
{
  for (int i = 1; i < argc; ++i)
  {
    const bool more = i + 1 < argc;
    if (!std::strcmp(argv[i], "--quick"))
    {
      o = Options{ 320, 180, 40, 2, 1 };
    }
    else if (!std::strcmp(argv[i], "--size") && more)
    {
      if (std::sscanf(argv[++i], "%dx%d", &o.W, &o.H) != 2 || o.W <= 0 || o.H <= 0)
      {
        return false;
      }
    }
    else if (!std::strcmp(argv[i], "--rounds") && more)
    {
      o.Rounds = std::max(1, std::atoi(argv[++i]));
    }
    else if (!std::strcmp(argv[i], "--only") && more)
    {
      const std::string f = argv[++i];
      o.Only = f == "face" ? vtkBlinnPhongPass::FACE
        : f == "vertex"    ? vtkBlinnPhongPass::VERTEX
        : f == "fragment"  ? vtkBlinnPhongPass::FRAGMENT
                           : -2;
      if (o.Only == -2)
      {
        return false;
      }
    }
    else if (!std::strcmp(argv[i], "--no-raster"))
    {
      o.Raster = false;
    }
    else if (!std::strcmp(argv[i], "--no-culling"))
    {
      o.Culling = false;
    }
    else if (!std::strcmp(argv[i], "--runs") && more)
    {
      o.Runs = std::max(1, std::atoi(argv[++i]));
    }
    else
    {
      return false;
    }
  }
  return true;
}
}

int main(int argc, char** argv)
{
  Options o;
  if (!Parse(argc, argv, o))
  {
    std::fprintf(stderr,
      "usage: %s [--quick] [--size WxH] [--rounds N] [--runs R] [--only FREQ] "
      "[--no-raster] [--no-culling]\n",
      argv[0]);
    return 2;
  }
  void* display = vtkshade::OpenDisplay(); // one X connection for all the windows
  std::printf("vtkshading-bench-cache: %dx%d, sphere theta %d (~%d triangles) + ground, 2 point "
              "lights, orbit 1 degree/frame, %d rounds x %d runs; load average %s\n",
    o.W, o.H, o.Theta, 2 * o.Theta * (o.Theta / 2 - 2) + 200, o.Rounds, o.Runs,
    LoadAverage().c_str());
  bool ok = true;
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
  {
    if (o.Only >= 0 && f != o.Only)
    {
      continue;
    }
    std::vector<double> shadowRatio, controlRatio, pairedShadow, pairedControl;
    std::vector<double> rays, cached, primary, rasterized, stage, culled;
    for (int run = 0; run < o.Runs; ++run)
    {
      View plain(o, f, false), shadowed(o, f, true), control(o, f, false);
      std::vector<double> a, s, c;
      double firstCulling = -1.0;
      for (int round = -3; round < o.Rounds; ++round)
      {
        // The order rotates round by round, so that no window always comes first.
        View* order[3] = { &plain, &shadowed, &control };
        std::rotate(order, order + (round + 3) % 3, order + 3);
        double t[3];
        for (View* v : order)
        {
          t[v == &plain ? 0 : (v == &shadowed ? 1 : 2)] = v->Frame();
        }
        const double ta = t[0], ts = t[1], tc = t[2];
        if (firstCulling < 0.0)
        {
          firstCulling = shadowed.Pass->GetLastShadowCullingTime();
        }
        if (round >= 0)
        {
          a.push_back(ta);
          s.push_back(ts);
          c.push_back(tc);
          rays.push_back(double(shadowed.Pass->GetNumberOfRaysLastFrame()));
          cached.push_back(double(shadowed.Pass->GetNumberOfCachedShadingPointsLastFrame()));
          primary.push_back(double(shadowed.Pass->GetNumberOfPrimaryRaysLastFrame()));
          rasterized.push_back(
            double(shadowed.Pass->GetNumberOfRasterizedShadingPointsLastFrame()));
          stage.push_back(1e3 * shadowed.Pass->GetLastRayTime());
          culled.push_back(double(shadowed.Pass->GetNumberOfCulledShadowRaysLastFrame()));
        }
      }
      shadowRatio.push_back(Median(s) / Median(a));
      controlRatio.push_back(Median(c) / Median(a));
      // The same ratios round by round (each frame against the plain frame of its own round),
      // less sensitive to drift across the run.
      std::vector<double> ps, pc;
      for (size_t i = 0; i < a.size(); ++i)
      {
        ps.push_back(s[i] / a[i]);
        pc.push_back(c[i] / a[i]);
      }
      pairedShadow.push_back(Median(ps));
      pairedControl.push_back(Median(pc));
      std::printf("  %-8s run %d: no shadows %.1f ms, shadows %.1f ms, A/A control %.1f ms "
                  "(median frames); cache %lld bytes; shader rewrites %lld / %lld / %lld\n",
        vtkBlinnPhongPass::GetFrequencyAsString(f), run + 1, Median(a), Median(s), Median(c),
        static_cast<long long>(shadowed.Pass->GetCacheMemory()),
        static_cast<long long>(plain.Pass->GetNumberOfShaderBuilds()),
        static_cast<long long>(shadowed.Pass->GetNumberOfShaderBuilds()),
        static_cast<long long>(control.Pass->GetNumberOfShaderBuilds()));
      ok = ok && shadowed.Pass->GetNumberOfBVHBuilds() == 1;
      // The orbit moves only the camera: the lights are classified once (not at all at Vertex,
      // whose points are on no one triangle).
      ok = ok &&
        shadowed.Pass->GetNumberOfShadowCullings() ==
          (o.Culling && f != vtkBlinnPhongPass::VERTEX ? 1 : 0);
      std::printf("           shadow culling: %lld classification(s), the first %.1f ms\n",
        static_cast<long long>(shadowed.Pass->GetNumberOfShadowCullings()), 1e3 * firstCulling);
    }
    auto range = [](const std::vector<double>& v)
    {
      return std::to_string(*std::min_element(v.begin(), v.end())).substr(0, 5) + ".." +
        std::to_string(*std::max_element(v.begin(), v.end())).substr(0, 5);
    };
    std::printf("%-8s shadows / no shadows: %.3f (runs %s); A/A control %.3f (runs %s); "
                "rays per orbit frame %.0f (median; %.0f primary), cached points %.0f, "
                "rasterized points %.0f, culled shadow rays %.0f; visibility stage %.1f ms "
                "(median)\n",
      vtkBlinnPhongPass::GetFrequencyAsString(f), Median(shadowRatio), range(shadowRatio).c_str(),
      Median(controlRatio), range(controlRatio).c_str(), Median(rays), Median(primary),
      Median(cached), Median(rasterized), Median(culled), Median(stage));
    std::printf("%-8s paired per round: shadows / no shadows %.3f (runs %s); A/A control %.3f "
                "(runs %s)\n",
      vtkBlinnPhongPass::GetFrequencyAsString(f), Median(pairedShadow), range(pairedShadow).c_str(),
      Median(pairedControl), range(pairedControl).c_str());
  }
  std::printf("load average at the end: %s\n", LoadAverage().c_str());
  vtkshade::CloseDisplay(display);
  return ok ? 0 : 1;
}
