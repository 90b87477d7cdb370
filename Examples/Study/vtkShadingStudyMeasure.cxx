// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingStudyMeasure.h"

#include "vtkShadingReference.h"
#include "vtkShadingSceneReader.h"

#include "vtkActor.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPolyData.h"
#include "vtkRenderStepsPass.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace vtkShadingStudy
{

//------------------------------------------------------------------------------------------------
// The GPU scene.
GpuScene::GpuScene()
{
  this->Window->SetOffScreenRendering(1);
  this->Window->SetMultiSamples(0);
  this->Window->SetSize(kImageSize, kImageSize);
  this->Window->AddRenderer(this->Renderer);
  this->Renderer->SetBackground(0.0, 0.0, 0.0);
  this->Renderer->AutomaticLightCreationOff();
  this->Pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
  this->Pass->UseVisibilityCacheOff(); // every timed frame traces: the study measures that cost
  this->Float.Wrap(this->Renderer, this->Pass);
}

void GpuScene::SetScene(const SceneSpec& s)
{
  ConfigureRenderer(this->Renderer, s);
}

void GpuScene::SetMeshes(
  const std::vector<vtkPolyData*>& meshes, const std::vector<MaterialSpec>& mats)
{
  this->Renderer->RemoveAllViewProps();
  for (size_t k = 0; k < meshes.size(); ++k)
  {
    this->Renderer->AddActor(MakeActor(meshes[k], mats[k]));
  }
  this->Renderer->ResetCameraClippingRange();
}

void GpuScene::SetEffects(bool shadows, int aoSamples)
{
  this->Renderer->SetUseShadows(shadows);
  this->Pass->SetAmbientOcclusionSamples(aoSamples);
}

Frame GpuScene::Render(int frequency, int frames, FrameTimes& times)
{
  this->Pass->SetFrequency(frequency);
  std::vector<float> rgb;
  int w = 0, h = 0;
  bool isFloat = false;
  auto once = [&]
  {
    const double t0 = NowMs();
    this->Window->Render();
    isFloat = this->Float.Read(this->Window, rgb, w, h) && w == kImageSize && h == kImageSize;
    const double build = 1000.0 * this->Pass->GetLastBVHBuildTime();
    if (build > 0.0)
    {
      this->BuildMs = build;
    }
    return NowMs() - t0;
  };
  times.FirstFrameMs = once();
  std::vector<double> draw, rays;
  for (int k = 0; k < frames; ++k)
  {
    const double total = once();
    const double r = 1000.0 * this->Pass->GetLastRayTime();
    rays.push_back(r);
    draw.push_back(total - r - 1000.0 * this->Pass->GetLastBVHBuildTime());
  }
  auto median = [](std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  };
  times.DrawMs = median(draw);
  times.RaysMs = median(rays);
  times.BVHMs = this->Pass->GetNumberOfBVHBuilds() > 0 ? this->BuildMs : 0.0;
  times.Rays = this->Pass->GetNumberOfRaysLastFrame();
  times.AORays = this->Pass->GetNumberOfAmbientOcclusionRaysLastFrame();
  Frame f;
  f.W = f.H = kImageSize;
  const size_t n = static_cast<size_t>(kImageSize) * kImageSize;
  f.RGB.resize(3 * n);
  if (isFloat)
  {
    f.Readback = FloatReadback::Name();
    f.RGB.assign(rgb.begin(), rgb.end());
  }
  else
  {
    f.Readback = "uint8"; // the window's 8-bit pixels
    vtkNew<vtkUnsignedCharArray> pixels;
    this->Window->GetPixelData(0, 0, kImageSize - 1, kImageSize - 1, 0, pixels, 0);
    for (size_t k = 0; k < 3 * n; ++k)
    {
      f.RGB[k] = pixels->GetValue(static_cast<vtkIdType>(k)) / 255.0;
    }
  }
  f.Coverage.resize(n);
  for (size_t p = 0; p < n; ++p)
  {
    const double* c = &f.RGB[3 * p];
    f.Coverage[p] = (c[0] > 0.0 || c[1] > 0.0 || c[2] > 0.0) ? 1 : 0;
  }
  return f;
}

std::string GpuScene::GLRenderer()
{
  this->Window->Render(); // the context exists after the first render
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(this->Window);
  if (!gl)
  {
    return "unknown";
  }
  std::istringstream caps(gl->ReportCapabilities());
  std::string line;
  while (std::getline(caps, line))
  {
    const std::string key = "OpenGL renderer string:";
    if (line.compare(0, key.size(), key) == 0)
    {
      return line.substr(line.find_first_not_of(' ', key.size()));
    }
  }
  return "unknown";
}

//------------------------------------------------------------------------------------------------
// The CPU reference (Embree, double), with the BVH build and the rays timed apart.
namespace
{
glm::dvec3 Vec(const V3& v)
{
  return glm::dvec3(v.X, v.Y, v.Z);
}

/// The reference scene of `s`: the meshes through the module's scene reader, the lights of the
/// truth (TruthLight), and the effects of `run`.
vtkShadingCore::ReferenceScene ReferenceSceneOf(
  const SceneSpec& s, const std::vector<vtkPolyData*>& meshes, const ReferenceRun& run)
{
  vtkShadingCore::ReferenceScene scene;
  vtkNew<vtkRenderer> actors; // holds the meshes as the GPU scene draws them
  for (size_t k = 0; k < meshes.size(); ++k)
  {
    actors->AddActor(MakeActor(meshes[k], s.Materials[k]));
  }
  std::vector<vtkShadingScene::SceneMesh> sources = vtkShadingScene::Meshes(actors);
  vtkShadingScene::ReferenceMeshes(sources, scene.Meshes);
  for (const LightSpec& l : s.Lights)
  {
    const Light t = TruthLight(l);
    vtkShadingCore::BlinnPhongLight bl;
    bl.Positional = t.Positional;
    bl.Position = Vec(t.Position);
    bl.ToLight = Vec(t.ToLight);
    bl.DiffuseI = Vec(t.DiffuseI);
    bl.SpecularI = Vec(t.SpecularI);
    scene.Lights.push_back(bl);
  }
  scene.Ambient = Vec(s.Ambient);
  scene.Shadows = run.Shadows;
  scene.AOSamples = run.AOSamples;
  scene.AODistance = 1.0;
  return scene;
}
}

Frame RenderReference(const SceneSpec& s, const std::vector<vtkPolyData*>& meshes,
  const ReferenceRun& run, FrameTimes& times)
{
  const vtkShadingCore::ReferenceScene scene = ReferenceSceneOf(s, meshes, run);
  vtkShadingCore::ReferenceCamera cam;
  cam.Position = Vec(s.View.Position);
  cam.FocalPoint = Vec(s.View.FocalPoint);
  cam.ViewUp = Vec(s.View.ViewUp);
  cam.ViewAngle = s.View.ViewAngle;
  vtkShadingCore::ReferenceRenderer rr;
  double t0 = NowMs();
  rr.SetScene(scene);
  times.BVHMs = NowMs() - t0;
  t0 = NowMs();
  const vtkShadingCore::ReferenceImage img = rr.Render(
    cam, kImageSize, kImageSize, static_cast<vtkShadingCore::ShadingFrequency>(run.Frequency));
  times.RaysMs = NowMs() - t0;
  Frame f;
  f.Readback = "float64"; // no read-back: the reference's image is computed in double
  f.W = img.Width;
  f.H = img.Height;
  f.RGB.assign(img.RGB.begin(), img.RGB.end());
  f.Coverage.resize(img.Triangle.size());
  for (size_t p = 0; p < img.Triangle.size(); ++p)
  {
    f.Coverage[p] = img.Triangle[p] >= 0 ? 1 : 0;
  }
  return f;
}

//------------------------------------------------------------------------------------------------
// Errors.
ErrorStats Compare(const Frame& truth, const Frame& test)
{
  return CompareImages(truth.W, truth.H, truth.RGB, truth.Coverage, test.RGB, test.Coverage);
}

Frame FromTruth(const TruthImage& t)
{
  Frame f;
  f.W = t.Width;
  f.H = t.Height;
  f.RGB = t.RGB;
  f.Coverage = t.Coverage;
  return f;
}

void SetTimes(Row& r, const FrameTimes& t)
{
  r.DrawMs = t.DrawMs;
  r.FirstFrameMs = t.FirstFrameMs;
  r.BVHMs = t.BVHMs;
  r.RaysMs = t.RaysMs;
  r.Rays = t.Rays;
  r.AORays = t.AORays;
}

void SetError(Row& r, const ErrorStats& e)
{
  r.RMSE = e.RMSE;
  r.Max = e.Max;
  r.InteriorRMSE = e.InteriorRMSE;
  r.InteriorMax = e.InteriorMax;
  r.SilhouetteRMSE = e.SilhouetteRMSE;
  r.SilhouetteMax = e.SilhouetteMax;
  r.InteriorPixels = e.InteriorPixels;
  r.SilhouettePixels = e.SilhouettePixels;
}

//------------------------------------------------------------------------------------------------
// Progress.
double Progress::Weight(long long tris, bool cpu)
{
  return (cpu ? 3.0 : 1.0) + tris / 40000.0;
}

void Progress::Plan(long long tris, bool cpu, int count)
{
  this->Total += count;
  this->TotalWeight += count * Weight(tris, cpu);
}

void Progress::Begin()
{
  this->Start = NowMs();
}

void Progress::Done(const Row& r)
{
  ++this->Count;
  this->DoneWeight += Weight(r.Triangles, r.Renderer == "cpu-reference");
  const double elapsed = (NowMs() - this->Start) / 1000.0;
  const double left =
    this->DoneWeight > 0 ? elapsed * (this->TotalWeight - this->DoneWeight) / this->DoneWeight : 0;
  std::fprintf(stderr, "\r[%d/%d] %-9s %-8s %-7s %8lld tris  %5.0f s elapsed, ~%4.0f s left   ",
    this->Count, this->Total, r.Surface.c_str(), r.Frequency.c_str(), r.Weighting.c_str(),
    r.Triangles, elapsed, std::max(0.0, left));
  std::fflush(stderr);
}

} // namespace vtkShadingStudy
