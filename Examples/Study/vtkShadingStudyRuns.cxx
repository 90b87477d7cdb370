// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingStudyRuns.h"

#include "vtkBlinnPhongPass.h"
#include "vtkVertexNormals.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cstdio>

namespace vtkShadingStudy
{

void Study::GpuLevel(
  const SceneSpec& spec, vtkPolyData* mesh, const Frame& truth, const std::string& reference)
{
  const long long tris = mesh->GetNumberOfPolys();
  this->Gpu.SetScene(spec);
  auto run = [&](int freq, vtkPolyData* pd, const std::string& w, double normalsMs)
  {
    this->Gpu.SetMeshes({ pd }, spec.Materials);
    Row r;
    r.Surface = spec.Name;
    r.Renderer = "gpu-pass";
    r.Frequency = FrequencyName(freq);
    r.Weighting = w;
    r.Precision = "float";
    r.Triangles = tris;
    r.Reference = reference;
    r.NormalsMs = normalsMs;
    FrameTimes t;
    const Frame f = this->Gpu.Render(freq, this->Plan.Frames, t);
    r.DrawMs = t.DrawMs;
    r.FirstFrameMs = t.FirstFrameMs;
    r.Readback = f.Readback;
    SetError(r, Compare(truth, f));
    this->Rows.push_back(r);
    this->Bar.Done(r);
  };
  run(vtkBlinnPhongPass::FACE, mesh, "face", 0.0);
  for (int w : Weightings())
  {
    double ms = 0.0;
    vtkSmartPointer<vtkPolyData> pd = WithNormals(mesh, w, &ms, this->NormalsReps(tris));
    for (int freq : { vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
    {
      run(freq, pd, WeightingName(w), ms);
    }
  }
}

namespace
{
using MeshList = std::vector<vtkSmartPointer<vtkPolyData>>;

std::vector<vtkPolyData*> Raw(const MeshList& m)
{
  std::vector<vtkPolyData*> r;
  for (auto& pd : m)
  {
    r.push_back(pd);
  }
  return r;
}

/// Plans every configuration for the progress line (9 per GPU level: Face, and Vertex and
/// Fragment with 4 weightings; 9 per falloff level and renderer: 3 frequencies x 3 effects; the
/// AO sweep: 3 frequencies x its sample counts).
void PlanProgress(Study& study, long long bunnyTris)
{
  const StudyPlan& plan = study.Plan;
  for (size_t s = 0; s < plan.Surfaces.size(); ++s)
  {
    for (int n : plan.Levels)
    {
      study.Bar.Plan(static_cast<long long>(n) * n, false, 9);
    }
  }
  for (int n : plan.SphereExtra)
  {
    study.Bar.Plan(static_cast<long long>(n) * n, false, 9);
  }
  for (long long t : plan.BunnyDecimated)
  {
    study.Bar.Plan(t, false, 9);
  }
  for (int k = 0; k <= plan.BunnySubdivisions; ++k)
  {
    study.Bar.Plan(bunnyTris << (2 * k), false, 9);
  }
  for (int n : plan.FalloffLevels)
  {
    study.Bar.Plan(static_cast<long long>(n) * n * 3 / 2, false, 9);
    study.Bar.Plan(static_cast<long long>(n) * n * 3 / 2, true, 9);
  }
  const long long sweepTris = static_cast<long long>(plan.AOSweepLevel) * plan.AOSweepLevel * 3 / 2;
  study.Bar.Plan(sweepTris, false, 3 * static_cast<int>(plan.AOSweep.size()));
  for (int n : plan.Levels)
  {
    study.Bar.Plan(static_cast<long long>(n) * n, true, 1);
    study.Bar.Plan(static_cast<long long>(n) * n, false, 1);
  }
}

/// The analytic surfaces against their exact truth (kept in study.Truths).
void RunAnalyticSurfaces(Study& study)
{
  for (const std::string& s : study.Plan.Surfaces)
  {
    const SceneSpec spec = AnalyticSpec(s);
    const double t0 = NowMs();
    study.Truths[s] =
      FromTruth(RenderTruth(TruthScene(spec, false), spec.View, kImageSize, kImageSize));
    study.TruthMs += NowMs() - t0;
    std::vector<int> levels = study.Plan.Levels;
    if (s == "sphere")
    {
      levels.insert(levels.end(), study.Plan.SphereExtra.begin(), study.Plan.SphereExtra.end());
    }
    for (int n : levels)
    {
      vtkSmartPointer<vtkPolyData> mesh = SurfaceMesh(s, n);
      study.GpuLevel(spec, mesh, study.Truths[s], "analytic");
    }
  }
}

/// The bunny: decimated, as shipped, then Loop-subdivided; the reference is the Fragment image
/// (area weighting) of one subdivision more than the finest row.
void RunBunny(Study& study, vtkPolyData* bunny)
{
  const int subdiv = study.Plan.BunnySubdivisions;
  const SceneSpec spec = BunnySpec(bunny);
  vtkSmartPointer<vtkPolyData> finest = Subdivide(bunny, subdiv + 1);
  study.Gpu.SetScene(spec);
  study.Gpu.SetMeshes({ WithNormals(finest, vtkVertexNormals::AREA, nullptr, 1) }, spec.Materials);
  FrameTimes unused;
  const Frame reference = study.Gpu.Render(vtkBlinnPhongPass::FRAGMENT, 1, unused);
  const std::string refName =
    "loop" + std::to_string(subdiv + 1) + "-fragment-" + std::to_string(finest->GetNumberOfPolys());
  MeshList meshes;
  for (long long t : study.Plan.BunnyDecimated)
  {
    meshes.push_back(Decimate(bunny, t));
  }
  meshes.push_back(bunny);
  for (int k = 1; k <= subdiv; ++k)
  {
    meshes.push_back(Subdivide(bunny, k));
  }
  for (auto& m : meshes)
  {
    study.GpuLevel(spec, m, reference, refName);
  }
}

/// A falloff row's scene fields at frequency `f` (area-weighted normals but for Face).
Row FalloffRow(int f, long long tris, double normalsMs)
{
  Row r;
  r.Surface = "falloff";
  r.Frequency = FrequencyName(f);
  r.Weighting = f == vtkBlinnPhongPass::FACE ? "face" : "area";
  r.Triangles = tris;
  r.NormalsMs = f == vtkBlinnPhongPass::FACE ? 0.0 : normalsMs;
  return r;
}

/// What the falloff rows are compared with, by effect (none, shadows, shadows+ao).
struct FalloffTruths
{
  Frame Plain, Shadows, AO;
  std::string AOName; ///< the AO reference's name in the rows
};

/// One falloff level: each renderer without effects, with shadows, then with shadows and AO: the
/// GPU pass (Embree visibility at the frequency) and the CPU reference.
void RunFalloffLevel(
  Study& study, const SceneSpec& spec, const MeshList& level, const FalloffTruths& truths)
{
  const int aoSamples = study.Plan.AOSamples;
  const std::vector<vtkPolyData*> meshes = Raw(level);
  long long tris = 0;
  double normalsMs = 0.0;
  for (size_t k = 0; k < meshes.size(); ++k)
  {
    tris += meshes[k]->GetNumberOfPolys();
    double ms = 0.0;
    WithNormals(meshes[k], vtkVertexNormals::AREA, &ms, 3);
    normalsMs += ms;
  }
  study.Gpu.SetMeshes(meshes, spec.Materials);
  for (const bool gpu : { true, false })
  {
    for (int effect = 0; effect < 3; ++effect)
    {
      if (gpu)
      {
        study.Gpu.SetEffects(effect > 0, effect == 2 ? aoSamples : 0);
      }
      for (int f : Frequencies())
      {
        Row r = FalloffRow(f, tris, normalsMs);
        r.Renderer = gpu ? "gpu-pass" : "cpu-reference";
        r.Precision = gpu ? "float" : "double";
        r.Effects = effect == 0 ? "none" : (effect == 1 ? "shadows" : "shadows+ao");
        r.Reference = effect == 2 ? truths.AOName : (effect == 1 ? "analytic-shadows" : "analytic");
        FrameTimes t;
        const Frame fr = gpu
          ? study.Gpu.Render(f, study.Plan.Frames, t)
          : RenderReference(spec, meshes, { f, effect > 0, effect == 2 ? aoSamples : 0 }, t);
        SetTimes(r, t);
        r.Readback = fr.Readback;
        r.AOSamples = effect == 2 ? aoSamples : 0;
        SetError(
          r, Compare(effect == 0 ? truths.Plain : (effect == 1 ? truths.Shadows : truths.AO), fr));
        study.Rows.push_back(r);
        study.Bar.Done(r);
      }
    }
  }
  study.Gpu.SetEffects(false, 0);
}

/// The AO sweep: the GPU pass with AO alone (no shadows) at each of the plan's sample counts and
/// every frequency, on the falloff level plan.AOSweepLevel, against the same pass and frequency
/// with plan.AOReferenceSamples samples (effects "ao").
void RunAOSweep(Study& study, const SceneSpec& spec)
{
  const StudyPlan& plan = study.Plan;
  MeshList level = FalloffMeshes(plan.AOSweepLevel);
  long long tris = 0;
  double normalsMs = 0.0;
  for (auto& pd : level)
  {
    tris += pd->GetNumberOfPolys();
    double ms = 0.0;
    pd = WithNormals(pd, vtkVertexNormals::AREA, &ms, 3);
    normalsMs += ms;
  }
  study.Gpu.SetMeshes(Raw(level), spec.Materials);
  for (int f : Frequencies())
  {
    FrameTimes unused;
    study.Gpu.SetEffects(false, plan.AOReferenceSamples);
    const Frame reference = study.Gpu.Render(f, 0, unused);
    const std::string refName = std::string("gpu-") + FrequencyName(f) + "-ao" +
      std::to_string(plan.AOReferenceSamples) + "-" + std::to_string(tris);
    for (int n : plan.AOSweep)
    {
      study.Gpu.SetEffects(false, n);
      Row r = FalloffRow(f, tris, normalsMs);
      r.Renderer = "gpu-pass";
      r.Precision = "float";
      r.Effects = "ao";
      r.AOSamples = n;
      r.Reference = refName;
      FrameTimes t;
      const Frame fr = study.Gpu.Render(f, plan.Frames, t);
      SetTimes(r, t);
      r.Readback = fr.Readback;
      SetError(r, Compare(reference, fr));
      study.Rows.push_back(r);
      study.Bar.Done(r);
    }
  }
  study.Gpu.SetEffects(false, 0);
}

/// The falloff scene at every level. Truth: analytic plane and sphere, analytic shadows; AO rows
/// against the CPU reference's Fragment image with shadows and AO at the finest level.
void RunFalloff(Study& study)
{
  const SceneSpec spec = FalloffSpec();
  FalloffTruths truths;
  truths.Plain = FromTruth(RenderTruth(TruthScene(spec, false), spec.View, kImageSize, kImageSize));
  truths.Shadows =
    FromTruth(RenderTruth(TruthScene(spec, true), spec.View, kImageSize, kImageSize));
  std::vector<MeshList> levels;
  for (int n : study.Plan.FalloffLevels)
  {
    MeshList m = FalloffMeshes(n);
    for (auto& pd : m)
    {
      pd = WithNormals(pd, vtkVertexNormals::AREA, nullptr, 1);
    }
    levels.push_back(m);
  }
  FrameTimes unused;
  truths.AO = RenderReference(
    spec, Raw(levels.back()), { vtkBlinnPhongPass::FRAGMENT, true, study.Plan.AOSamples }, unused);
  long long finestTris = 0;
  for (auto& pd : levels.back())
  {
    finestTris += pd->GetNumberOfPolys();
  }
  truths.AOName = "cpu-fragment-shadows+ao-" + std::to_string(finestTris);
  study.Gpu.SetScene(spec);
  for (const MeshList& level : levels)
  {
    RunFalloffLevel(study, spec, level, truths);
  }
  RunAOSweep(study, spec);
}

/// Float against double on the sphere at Fragment frequency: the CPU reference (double) and the
/// GPU pass with normals computed from double points.
void RunPrecision(Study& study)
{
  const SceneSpec spec = AnalyticSpec("sphere");
  const Frame& truth = study.Truths["sphere"];
  study.Gpu.SetScene(spec);
  for (int n : study.Plan.Levels)
  {
    vtkSmartPointer<vtkPolyData> mesh = SurfaceMesh("sphere", n);
    double ms = 0.0;
    vtkSmartPointer<vtkPolyData> pd = WithNormals(mesh, vtkVertexNormals::AREA, &ms, 3);
    Row r;
    r.Surface = "sphere";
    r.Renderer = "cpu-reference";
    r.Frequency = "fragment";
    r.Weighting = "area";
    r.Precision = "double";
    r.Triangles = mesh->GetNumberOfPolys();
    r.Reference = "analytic";
    r.NormalsMs = ms;
    FrameTimes t;
    const Frame fr = RenderReference(spec, { pd }, { vtkBlinnPhongPass::FRAGMENT }, t);
    r.BVHMs = t.BVHMs;
    r.RaysMs = t.RaysMs;
    r.Readback = fr.Readback;
    SetError(r, Compare(truth, fr));
    study.Rows.push_back(r);
    study.Bar.Done(r);

    vtkSmartPointer<vtkPolyData> dmesh = DoublePoints(mesh);
    Row g = r;
    g.Renderer = "gpu-pass";
    g.Precision = "double-points";
    g.BVHMs = g.RaysMs = 0.0;
    vtkSmartPointer<vtkPolyData> dpd = WithNormals(dmesh, vtkVertexNormals::AREA, &g.NormalsMs, 3);
    study.Gpu.SetMeshes({ dpd }, spec.Materials);
    FrameTimes gt;
    const Frame gf = study.Gpu.Render(vtkBlinnPhongPass::FRAGMENT, study.Plan.Frames, gt);
    g.DrawMs = gt.DrawMs;
    g.FirstFrameMs = gt.FirstFrameMs;
    g.Readback = gf.Readback;
    SetError(g, Compare(truth, gf));
    study.Rows.push_back(g);
    study.Bar.Done(g);
  }
}
}

void RunShadingStudy(Study& study, vtkPolyData* bunny)
{
  PlanProgress(study, bunny->GetNumberOfPolys());
  study.Bar.Begin();
  study.GLRenderer = study.Gpu.GLRenderer();
  RunAnalyticSurfaces(study);
  RunBunny(study, bunny);
  RunFalloff(study);
  RunPrecision(study);
  std::fprintf(stderr, "\n");
}

} // namespace vtkShadingStudy
