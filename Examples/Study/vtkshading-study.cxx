// SPDX-License-Identifier: BSD-3-Clause
/**
 * vtkshading-study: the project's main job. It shows what accuracy costs in time.
 *
 * Part 1 (vertex normals): every weighting of vtkVertexNormals, and VTK's vtkPolyDataNormals and
 * vtkTriangleMeshPointNormals, against the analytic normals of a sphere, a torus and an
 * ellipsoid (regular and jittered meshes), then the shipped bunny (normals_accuracy.md/csv).
 *
 * Part 2 (shading, the accuracy-cost study): every shading frequency of vtkBlinnPhongPass at
 * several tessellations and every normal weighting, on an analytic sphere, torus and ellipsoid
 * (error against the exact truth image of vtkShadingStudyTruth.h) and on the bunny (error against
 * the Fragment image of its finest Loop subdivision); the falloff scene (a sphere on a plane
 * under a near point light) with and without shadows and ambient occlusion on the CPU reference
 * renderer; float (GPU) against double (CPU reference, and normals from double points).
 *
 * Writes DIR/report.md, DIR/results.csv, DIR/figure8.png, DIR/error_vs_time.png and
 * DIR/normals_accuracy.md/csv, and prints DIR last. Progress goes to stderr.
 * Usage: vtkshading-study [--out DIR] [--full | --smoke]
 */
#include "vtkShadingDisplay.h"
#include "vtkShadingStudy.h"
#include "vtkShadingStudyMetrics.h"
#include "vtkShadingStudyTruth.h"

#include "vtkBlinnPhongPass.h"
#include "vtkShadingReference.h"
#include "vtkShadingAnalyticMeshes.h"
#include "vtkVertexNormals.h"

#include "vtkActor.h"
#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkLight.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPlaneSource.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkQuadricDecimation.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

using namespace vtkShadingStudy;

namespace
{
const int kSize = 256; // error images are kSize x kSize

const char* FrequencyName(int f)
{
  return f == vtkBlinnPhongPass::FACE ? "face"
                                      : (f == vtkBlinnPhongPass::VERTEX ? "vertex" : "fragment");
}

const int kWeightings[4] = { vtkVertexNormals::UNIFORM, vtkVertexNormals::AREA,
  vtkVertexNormals::ANGLE, vtkVertexNormals::MAX };

std::string Lower(const char* s)
{
  std::string r(s);
  for (char& c : r)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return r;
}

//------------------------------------------------------------------------------------------------
// Scene descriptions: one description feeds the truth, the GPU scene and the CPU reference.
struct LightSpec
{
  bool Positional = true;
  V3 Position; ///< positional: position; directional: a point towards the light
  double Intensity = 1.0;
  V3 Color{ 1.0, 1.0, 1.0 };
};

struct MaterialSpec
{
  double Ka = 0.2, Kd = 0.7, Ks = 0.5, P = 40.0;
  V3 AmbientColor{ 1.0, 1.0, 1.0 };
  V3 DiffuseColor{ 0.9, 0.7, 0.5 };
  V3 SpecularColor{ 1.0, 1.0, 1.0 };
  Material Truth() const
  {
    Material m;
    m.Ka = this->Ka * this->AmbientColor;
    m.Kd = this->Kd * this->DiffuseColor;
    m.Ks = this->Ks * this->SpecularColor;
    m.P = this->P;
    return m;
  }
};

struct SceneSpec
{
  std::string Name;
  Camera View;
  std::vector<LightSpec> Lights;
  V3 Ambient{ 0.3, 0.3, 0.3 };
  std::vector<Shape> Shapes;           ///< analytic objects (none for the bunny)
  std::vector<MaterialSpec> Materials; ///< one per object / mesh
};

Light TruthLight(const LightSpec& l)
{
  Light t;
  t.Positional = l.Positional;
  t.Position = l.Position;
  t.ToLight = Normalize(l.Position);
  t.DiffuseI = l.Intensity * l.Color;
  t.SpecularI = l.Intensity * l.Color;
  return t;
}

Scene TruthScene(const SceneSpec& s, bool shadows)
{
  Scene sc;
  for (size_t k = 0; k < s.Shapes.size(); ++k)
  {
    sc.Objects.push_back({ s.Shapes[k], s.Materials[k].Truth() });
  }
  for (const LightSpec& l : s.Lights)
  {
    sc.Lights.push_back(TruthLight(l));
  }
  sc.Ambient = s.Ambient;
  sc.Shadows = shadows;
  return sc;
}

SceneSpec AnalyticSpec(const std::string& name)
{
  SceneSpec s;
  s.Name = name;
  Shape shape;
  V3 eye(0.0, 0.0, 4.5);
  if (name == "sphere")
  {
    shape.Kind = ShapeKind::Sphere;
    shape.Radii = V3(1.0, 1.0, 1.0);
  }
  else if (name == "ellipsoid")
  {
    shape.Kind = ShapeKind::Ellipsoid;
    shape.Radii = V3(1.5, 1.0, 0.6); // vtkShadingAnalyticMeshes.h's Ellipsoid()
    eye = 6.0 * Normalize(V3(0.35, 0.5, 1.0));
  }
  else
  {
    shape.Kind = ShapeKind::Torus; // vtkShadingAnalyticMeshes.h's Torus(): R = 1, r = 0.4, axis z
    shape.MajorRadius = 1.0;
    shape.MinorRadius = 0.4;
    eye = V3(0.0, -4.0, 4.4);
  }
  s.Shapes.push_back(shape);
  s.Materials.push_back(MaterialSpec());
  s.View.Position = eye;
  s.View.FocalPoint = V3(0.0, 0.0, 0.0);
  s.View.ViewUp = V3(0.0, 1.0, 0.0);
  s.View.ViewAngle = 30.0;
  LightSpec key;
  key.Positional = true;
  key.Position = 0.6 * eye + V3(1.6, 1.8, 0.4);
  key.Intensity = 9.0;
  LightSpec fill;
  fill.Positional = false;
  fill.Position = Normalize(eye + V3(-3.0, -1.0, 0.0));
  fill.Intensity = 0.35;
  fill.Color = V3(0.6, 0.7, 1.0);
  s.Lights = { key, fill };
  return s;
}

/// The falloff scene: a unit sphere resting on a 6 x 6 plane under a near point light.
SceneSpec FalloffSpec()
{
  SceneSpec s;
  s.Name = "falloff";
  Shape plane;
  plane.Kind = ShapeKind::Square;
  plane.Center = V3(0.0, 0.0, 0.0);
  plane.HalfSize = 3.0;
  Shape ball;
  ball.Kind = ShapeKind::Sphere;
  ball.Center = V3(0.0, 0.0, 1.0);
  ball.Radii = V3(1.0, 1.0, 1.0);
  s.Shapes = { plane, ball };
  MaterialSpec pm;
  pm.Ka = 0.3;
  pm.Kd = 0.8;
  pm.Ks = 0.2;
  pm.P = 20.0;
  pm.DiffuseColor = V3(0.8, 0.8, 0.8);
  MaterialSpec bm;
  bm.Ka = 0.3;
  s.Materials = { pm, bm };
  s.Ambient = V3(0.4, 0.4, 0.4);
  s.View.Position = V3(0.0, -8.0, 5.5);
  s.View.FocalPoint = V3(0.0, 0.0, 0.4);
  s.View.ViewUp = V3(0.0, 0.0, 1.0);
  s.View.ViewAngle = 30.0;
  LightSpec key;
  key.Positional = true;
  key.Position = V3(1.8, -1.0, 2.6);
  key.Intensity = 8.0;
  s.Lights = { key };
  return s;
}

//------------------------------------------------------------------------------------------------
// Meshes.
vtkSmartPointer<vtkPolyData> AnalyticMesh(const std::string& surface, int n)
{
  if (surface == "sphere")
  {
    return vtkShadingTest::Sphere(n, n / 2 + 1).Mesh;
  }
  if (surface == "ellipsoid")
  {
    return vtkShadingTest::Ellipsoid(n, n / 2 + 1).Mesh;
  }
  return vtkShadingTest::Torus(n, n / 2).Mesh;
}

vtkSmartPointer<vtkPolyData> WithNormals(vtkPolyData* mesh, int weighting, double* ms, int reps)
{
  vtkSmartPointer<vtkPolyData> out;
  auto run = [&]
  {
    vtkNew<vtkVertexNormals> f;
    f->SetWeighting(weighting);
    f->SetInputData(mesh);
    f->Update();
    out = f->GetOutput();
  };
  const double t = MedianMs(run, reps);
  if (ms)
  {
    *ms = t;
  }
  return out;
}

/// A copy of a mesh with double-precision points.
vtkSmartPointer<vtkPolyData> DoublePoints(vtkPolyData* in)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(in->GetNumberOfPoints());
  for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
  {
    pts->SetPoint(i, in->GetPoint(i));
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(pts);
  out->SetPolys(in->GetPolys());
  return out;
}

/// The falloff scene's meshes at level n: the plane and the sphere (centre (0, 0, 1)).
std::vector<vtkSmartPointer<vtkPolyData>> FalloffMeshes(int n)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-3.0, -3.0, 0.0);
  plane->SetPoint1(3.0, -3.0, 0.0);
  plane->SetPoint2(-3.0, 3.0, 0.0);
  plane->SetResolution(std::max(1, n / 2), std::max(1, n / 2));
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(plane->GetOutputPort());
  tri->Update();
  auto p = vtkSmartPointer<vtkPolyData>::New();
  p->SetPoints(tri->GetOutput()->GetPoints());
  p->SetPolys(tri->GetOutput()->GetPolys());
  vtkSmartPointer<vtkPolyData> s = vtkShadingTest::Sphere(n, n / 2 + 1).Mesh;
  vtkPoints* sp = s->GetPoints();
  for (vtkIdType i = 0; i < sp->GetNumberOfPoints(); ++i)
  {
    double x[3];
    sp->GetPoint(i, x);
    x[2] += 1.0;
    sp->SetPoint(i, x);
  }
  return { p, s };
}

vtkSmartPointer<vtkPolyData> Bunny()
{
  vtkNew<vtkPLYReader> r;
  r->SetFileName(BunnyPath().c_str());
  r->Update();
  auto b = vtkSmartPointer<vtkPolyData>::New();
  b->SetPoints(r->GetOutput()->GetPoints());
  b->SetPolys(r->GetOutput()->GetPolys());
  return b;
}

vtkSmartPointer<vtkPolyData> Decimate(vtkPolyData* in, long long target)
{
  vtkNew<vtkQuadricDecimation> d;
  d->SetInputData(in);
  d->SetTargetReduction(1.0 - static_cast<double>(target) / in->GetNumberOfPolys());
  d->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(d->GetOutput()->GetPoints());
  out->SetPolys(d->GetOutput()->GetPolys());
  return out;
}

vtkSmartPointer<vtkPolyData> Subdivide(vtkPolyData* in, int times)
{
  vtkNew<vtkLoopSubdivisionFilter> l;
  l->SetInputData(in);
  l->SetNumberOfSubdivisions(times);
  l->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(l->GetOutput()->GetPoints());
  out->SetPolys(l->GetOutput()->GetPolys());
  return out;
}

SceneSpec BunnySpec(vtkPolyData* bunny)
{
  double b[6];
  bunny->GetBounds(b);
  const V3 c(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  const double len = bunny->GetLength();
  SceneSpec s;
  s.Name = "bunny";
  s.View.FocalPoint = c;
  s.View.Position = c + len * V3(0.35, 0.25, 1.55);
  s.View.ViewUp = V3(0.0, 1.0, 0.0);
  s.Materials.push_back(MaterialSpec());
  LightSpec key;
  key.Position = c + len * V3(0.9, 1.1, 1.4);
  key.Intensity = 9.0 * (len / 2.9) * (len / 2.9); // as bright at the bunny as on the sphere
  LightSpec fill;
  fill.Positional = false;
  fill.Position = Normalize(V3(-1.0, 0.2, 1.0));
  fill.Intensity = 0.35;
  fill.Color = V3(0.6, 0.7, 1.0);
  s.Lights = { key, fill };
  return s;
}

//------------------------------------------------------------------------------------------------
// Images: RGB in [0, 1] with coverage.
struct Frame
{
  int W = 0, H = 0;
  std::vector<double> RGB;
  std::vector<unsigned char> Coverage;
  std::vector<unsigned char> Bytes; ///< 8-bit RGB (GPU frames)
};

//------------------------------------------------------------------------------------------------
// The GPU scene: an offscreen window, the pass, one actor per mesh.
class GpuScene
{
public:
  GpuScene()
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(kSize, kSize);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Renderer->AutomaticLightCreationOff();
    this->Pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
    this->Renderer->SetPass(this->Pass);
  }

  void SetScene(const SceneSpec& s) { Configure(this->Renderer, s); }

  static void Configure(vtkRenderer* ren, const SceneSpec& s)
  {
    ren->SetAmbient(s.Ambient.X, s.Ambient.Y, s.Ambient.Z);
    ren->RemoveAllLights();
    for (const LightSpec& l : s.Lights)
    {
      vtkNew<vtkLight> light;
      light->SetLightTypeToSceneLight();
      light->SetPositional(l.Positional);
      light->SetPosition(l.Position.X, l.Position.Y, l.Position.Z);
      light->SetFocalPoint(0.0, 0.0, 0.0);
      light->SetConeAngle(180.0);
      light->SetIntensity(l.Intensity);
      light->SetDiffuseColor(l.Color.X, l.Color.Y, l.Color.Z);
      light->SetSpecularColor(l.Color.X, l.Color.Y, l.Color.Z);
      ren->AddLight(light);
    }
    vtkCamera* cam = ren->GetActiveCamera();
    cam->SetPosition(s.View.Position.X, s.View.Position.Y, s.View.Position.Z);
    cam->SetFocalPoint(s.View.FocalPoint.X, s.View.FocalPoint.Y, s.View.FocalPoint.Z);
    cam->SetViewUp(s.View.ViewUp.X, s.View.ViewUp.Y, s.View.ViewUp.Z);
    cam->SetViewAngle(s.View.ViewAngle);
    cam->SetParallelProjection(0);
  }

  static vtkSmartPointer<vtkActor> MakeActor(vtkPolyData* mesh, const MaterialSpec& m)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(mesh);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    p->SetAmbient(m.Ka);
    p->SetDiffuse(m.Kd);
    p->SetSpecular(m.Ks);
    p->SetAmbientColor(m.AmbientColor.X, m.AmbientColor.Y, m.AmbientColor.Z);
    p->SetDiffuseColor(m.DiffuseColor.X, m.DiffuseColor.Y, m.DiffuseColor.Z);
    p->SetSpecularColor(m.SpecularColor.X, m.SpecularColor.Y, m.SpecularColor.Z);
    vtkBlinnPhongPass::SetActorSpecularPower(actor, m.P);
    return actor;
  }

  void SetMeshes(const std::vector<vtkPolyData*>& meshes, const std::vector<MaterialSpec>& mats)
  {
    this->Renderer->RemoveAllViewProps();
    for (size_t k = 0; k < meshes.size(); ++k)
    {
      this->Renderer->AddActor(MakeActor(meshes[k], mats[k]));
    }
    this->Renderer->ResetCameraClippingRange();
  }

  /// Shadows (vtkRenderer::UseShadows) and ambient occlusion (samples, 0 = off) of the pass.
  void SetEffects(bool shadows, int aoSamples)
  {
    this->Renderer->SetUseShadows(shadows);
    this->Pass->SetAmbientOcclusionSamples(aoSamples);
  }

  /// Renders one warm-up frame and `frames` timed ones (Render() and the pixel read-back);
  /// returns the last frame. drawMs is the median frame time less the pass's ray stage
  /// (raysMs, its median: the CPU's Embree visibility work) and BVH build (bvhMs: the last
  /// build of the current geometry, which happens in the first frame after it changed).
  /// Coverage: any non-black pixel (the ambient term keeps every surface pixel above 0 and the
  /// background is black).
  Frame Render(int frequency, int frames, double& drawMs, double& firstMs, double* bvhMs = nullptr,
    double* raysMs = nullptr)
  {
    this->Pass->SetFrequency(frequency);
    vtkNew<vtkUnsignedCharArray> pixels;
    auto once = [&]
    {
      const double t0 = NowMs();
      this->Window->Render();
      this->Window->GetPixelData(0, 0, kSize - 1, kSize - 1, 0, pixels, 0);
      const double build = 1000.0 * this->Pass->GetLastBVHBuildTime();
      if (build > 0.0)
      {
        this->BuildMs = build;
      }
      return NowMs() - t0;
    };
    firstMs = once();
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
    drawMs = median(draw);
    if (raysMs)
    {
      *raysMs = median(rays);
    }
    if (bvhMs)
    {
      *bvhMs = this->Pass->GetNumberOfBVHBuilds() > 0 ? this->BuildMs : 0.0;
    }
    Frame f;
    f.W = f.H = kSize;
    const size_t n = static_cast<size_t>(kSize) * kSize;
    f.Bytes.assign(pixels->GetPointer(0), pixels->GetPointer(0) + 3 * n);
    f.RGB.resize(3 * n);
    f.Coverage.resize(n);
    for (size_t p = 0; p < n; ++p)
    {
      const unsigned char* c = &f.Bytes[3 * p];
      for (int k = 0; k < 3; ++k)
      {
        f.RGB[3 * p + k] = c[k] / 255.0;
      }
      f.Coverage[p] = (c[0] | c[1] | c[2]) ? 1 : 0;
    }
    return f;
  }

  std::string GLRenderer()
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

  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkBlinnPhongPass> Pass;
  double BuildMs = 0.0; // the last BVH build of the pass (ms)
};

//------------------------------------------------------------------------------------------------
// The CPU reference (Embree, double), with the BVH build and the rays timed apart.
vtkShadingCore::ReferenceMesh ReferenceMeshOf(vtkPolyData* pd, const MaterialSpec& m)
{
  vtkShadingCore::ReferenceMesh rm;
  const vtkIdType np = pd->GetNumberOfPoints();
  rm.Points.resize(np);
  rm.Normals.assign(np, glm::dvec3(0.0, 0.0, 1.0));
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < np; ++i)
  {
    double x[3];
    pd->GetPoint(i, x);
    rm.Points[i] = glm::dvec3(x[0], x[1], x[2]);
    if (normals)
    {
      normals->GetTuple(i, x);
      rm.Normals[i] = glm::dvec3(x[0], x[1], x[2]);
    }
  }
  vtkCellArray* polys = pd->GetPolys();
  vtkNew<vtkIdList> ids;
  rm.Triangles.reserve(polys->GetNumberOfCells());
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k)
    {
      rm.Triangles.emplace_back(static_cast<uint32_t>(ids->GetId(0)),
        static_cast<uint32_t>(ids->GetId(k)), static_cast<uint32_t>(ids->GetId(k + 1)));
    }
  }
  const Material t = m.Truth();
  rm.Material.Ambient = glm::dvec3(t.Ka.X, t.Ka.Y, t.Ka.Z);
  rm.Material.Diffuse = glm::dvec3(t.Kd.X, t.Kd.Y, t.Kd.Z);
  rm.Material.Specular = glm::dvec3(t.Ks.X, t.Ks.Y, t.Ks.Z);
  rm.Material.Power = t.P;
  return rm;
}

Frame RenderReference(const SceneSpec& s, const std::vector<vtkPolyData*>& meshes, int frequency,
  bool shadows, int aoSamples, double& bvhMs, double& raysMs)
{
  vtkShadingCore::ReferenceScene scene;
  for (size_t k = 0; k < meshes.size(); ++k)
  {
    scene.Meshes.push_back(ReferenceMeshOf(meshes[k], s.Materials[k]));
  }
  for (const LightSpec& l : s.Lights)
  {
    const Light t = TruthLight(l);
    vtkShadingCore::BlinnPhongLight bl;
    bl.Positional = t.Positional;
    bl.Position = glm::dvec3(t.Position.X, t.Position.Y, t.Position.Z);
    bl.ToLight = glm::dvec3(t.ToLight.X, t.ToLight.Y, t.ToLight.Z);
    bl.DiffuseI = glm::dvec3(t.DiffuseI.X, t.DiffuseI.Y, t.DiffuseI.Z);
    bl.SpecularI = glm::dvec3(t.SpecularI.X, t.SpecularI.Y, t.SpecularI.Z);
    scene.Lights.push_back(bl);
  }
  scene.Ambient = glm::dvec3(s.Ambient.X, s.Ambient.Y, s.Ambient.Z);
  scene.Shadows = shadows;
  scene.AOSamples = aoSamples;
  scene.AODistance = 1.0;
  vtkShadingCore::ReferenceCamera cam;
  cam.Position = glm::dvec3(s.View.Position.X, s.View.Position.Y, s.View.Position.Z);
  cam.FocalPoint = glm::dvec3(s.View.FocalPoint.X, s.View.FocalPoint.Y, s.View.FocalPoint.Z);
  cam.ViewUp = glm::dvec3(s.View.ViewUp.X, s.View.ViewUp.Y, s.View.ViewUp.Z);
  cam.ViewAngle = s.View.ViewAngle;
  vtkShadingCore::ReferenceRenderer rr;
  double t0 = NowMs();
  rr.SetScene(scene);
  bvhMs = NowMs() - t0;
  t0 = NowMs();
  const vtkShadingCore::ReferenceImage img =
    rr.Render(cam, kSize, kSize, static_cast<vtkShadingCore::ShadingFrequency>(frequency));
  raysMs = NowMs() - t0;
  Frame f;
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
// Progress on stderr: configurations done/total and the time left (estimated from the work done,
// weighted by triangle count).
class Progress
{
public:
  static double Weight(long long tris, bool cpu) { return (cpu ? 3.0 : 1.0) + tris / 40000.0; }
  void Plan(long long tris, bool cpu = false, int count = 1)
  {
    this->Total += count;
    this->TotalWeight += count * Weight(tris, cpu);
  }
  void Done(const Row& r)
  {
    ++this->Count;
    this->DoneWeight += Weight(r.Triangles, r.Renderer == "cpu-reference");
    const double elapsed = (NowMs() - this->Start) / 1000.0;
    const double left = this->DoneWeight > 0
      ? elapsed * (this->TotalWeight - this->DoneWeight) / this->DoneWeight
      : 0;
    std::fprintf(stderr, "\r[%d/%d] %-9s %-8s %-7s %8lld tris  %5.0f s elapsed, ~%4.0f s left   ",
      this->Count, this->Total, r.Surface.c_str(), r.Frequency.c_str(), r.Weighting.c_str(),
      r.Triangles, elapsed, std::max(0.0, left));
    std::fflush(stderr);
  }
  void Begin() { this->Start = NowMs(); }
  int Total = 0, Count = 0;
  double TotalWeight = 0, DoneWeight = 0, Start = 0;
};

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

//------------------------------------------------------------------------------------------------
struct Study
{
  StudyMode Mode = StudyMode::Quick;
  int Frames = 5;
  std::vector<Row> Rows;
  Progress Bar;
  GpuScene Gpu;

  int NormalsReps(long long tris) const { return tris > 200000 ? 1 : 3; }

  /// Face once (weighting "face"), then Vertex and Fragment with each weighting.
  void GpuLevel(const SceneSpec& spec, vtkPolyData* mesh, const Frame& truth,
    const std::string& reference, const std::vector<int>& weightings,
    const std::vector<int>& frequencies)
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
      const Frame f = this->Gpu.Render(freq, this->Frames, r.DrawMs, r.FirstFrameMs);
      SetError(r, Compare(truth, f));
      this->Rows.push_back(r);
      this->Bar.Done(r);
    };
    if (std::find(frequencies.begin(), frequencies.end(), vtkBlinnPhongPass::FACE) !=
      frequencies.end())
    {
      run(vtkBlinnPhongPass::FACE, mesh, "face", 0.0);
    }
    for (int w : weightings)
    {
      double ms = 0.0;
      vtkSmartPointer<vtkPolyData> pd = WithNormals(mesh, w, &ms, this->NormalsReps(tris));
      for (int freq : { vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
      {
        if (std::find(frequencies.begin(), frequencies.end(), freq) != frequencies.end())
        {
          run(freq, pd, Lower(vtkVertexNormals::GetWeightingAsString(w)), ms);
        }
      }
    }
  }
};

std::string Fmt(const char* f, double v)
{
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

//------------------------------------------------------------------------------------------------
// Outputs.
const Row* Find(const std::vector<Row>& rows, const std::string& surface,
  const std::string& frequency, const std::string& weighting, long long tris)
{
  for (const Row& r : rows)
  {
    if (r.Surface == surface && r.Frequency == frequency && r.Weighting == weighting &&
      r.Triangles == tris && r.Renderer == "gpu-pass" && r.Precision == "float" &&
      r.Effects == "none")
    {
      return &r;
    }
  }
  return nullptr;
}

/// The GPU rows of one surface, frequency and weighting, by triangle count.
std::vector<const Row*> Curve(const std::vector<Row>& rows, const std::string& surface,
  const std::string& frequency, const std::string& weighting)
{
  std::vector<const Row*> c;
  for (const Row& r : rows)
  {
    if (r.Surface == surface && r.Frequency == frequency && r.Weighting == weighting &&
      r.Renderer == "gpu-pass" && r.Precision == "float" && r.Effects == "none")
    {
      c.push_back(&r);
    }
  }
  std::sort(
    c.begin(), c.end(), [](const Row* a, const Row* b) { return a->Triangles < b->Triangles; });
  return c;
}

/// Non-dominated rows (no other row is both faster and more accurate), by time.
std::vector<const Row*> Pareto(std::vector<const Row*> rows)
{
  std::sort(rows.begin(), rows.end(),
    [](const Row* a, const Row* b)
    { return a->TotalMs() < b->TotalMs() || (a->TotalMs() == b->TotalMs() && a->RMSE < b->RMSE); });
  std::vector<const Row*> front;
  double best = 1e300;
  for (const Row* r : rows)
  {
    if (r->RMSE < best)
    {
      front.push_back(r);
      best = r->RMSE;
    }
  }
  return front;
}

std::string WeightingFor(const std::string& frequency)
{
  return frequency == "face" ? "face" : "area";
}

bool WritePNG(vtkRenderWindow* win, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputConnection(grab->GetOutputPort());
  w->Write();
  return w->GetErrorCode() == 0;
}

/// Figure 8: flat / Gouraud / Phong on spheres at three tessellations, each tile labelled.
void WriteFigure8(
  const std::vector<Row>& rows, const std::vector<int>& levels, const std::string& path)
{
  const SceneSpec spec = AnalyticSpec("sphere");
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  const int cols = 3, nrows = static_cast<int>(levels.size());
  win->SetSize(cols * kSize, nrows * kSize);
  const int freqs[3] = { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX,
    vtkBlinnPhongPass::FRAGMENT };
  const char* titles[3] = { "Face (flat)", "Vertex (Gouraud)", "Fragment (Phong)" };
  for (int r = 0; r < nrows; ++r)
  {
    vtkSmartPointer<vtkPolyData> mesh = AnalyticMesh("sphere", levels[r]);
    vtkSmartPointer<vtkPolyData> pd = WithNormals(mesh, vtkVertexNormals::AREA, nullptr, 1);
    for (int c = 0; c < cols; ++c)
    {
      vtkNew<vtkRenderer> ren;
      const int row = nrows - 1 - r;
      ren->SetViewport(
        double(c) / cols, double(row) / nrows, double(c + 1) / cols, double(row + 1) / nrows);
      ren->SetBackground(0.0, 0.0, 0.0);
      ren->AutomaticLightCreationOff();
      vtkNew<vtkBlinnPhongPass> pass;
      pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
      pass->SetFrequency(freqs[c]);
      ren->SetPass(pass);
      GpuScene::Configure(ren, spec);
      ren->AddActor(GpuScene::MakeActor(pd, spec.Materials[0]));
      ren->ResetCameraClippingRange();
      const std::string f = FrequencyName(freqs[c]);
      const Row* m = Find(rows, "sphere", f, WeightingFor(f), mesh->GetNumberOfPolys());
      std::string label =
        std::string(titles[c]) + ", " + std::to_string(mesh->GetNumberOfPolys()) + " triangles";
      if (m)
      {
        label += "\nRMSE " + Fmt("%.4f", m->RMSE) + " (interior " + Fmt("%.4f", m->InteriorRMSE) +
          ")\nmax " + Fmt("%.3f", m->Max) + ", " + Fmt("%.2f", m->TotalMs()) + " ms";
      }
      vtkNew<vtkTextActor> text;
      text->SetInput(label.c_str());
      text->GetTextProperty()->SetFontSize(12);
      text->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
      text->SetPosition(4, 4);
      ren->AddActor2D(text);
      win->AddRenderer(ren);
    }
  }
  win->Render();
  WritePNG(win, path);
}

// One plot of total time against RMSE (log-log safe: both bounded below) for `rows`.
vtkPlot* AddSeries(
  vtkChartXY* chart, int type, const std::vector<const Row*>& rows, const std::string& name)
{
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x, y;
  x->SetName("total time (ms)");
  y->SetName(name.c_str());
  for (const Row* r : rows)
  {
    x->InsertNextValue(std::max(r->TotalMs(), 1e-3));
    y->InsertNextValue(std::max(r->RMSE, 1e-5));
  }
  table->AddColumn(x);
  table->AddColumn(y);
  vtkPlot* plot = chart->AddPlot(type);
  plot->SetInputData(table, 0, 1); // the plot keeps the table
  return plot;
}

/// error_vs_time.png: RMSE against total time, log-log, one curve per frequency (sphere, area
/// weighting), and the Pareto front of every sphere configuration.
void WritePlot(const std::vector<Row>& rows, const std::string& path)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(900, 600);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle("Sphere: error against time (GPU pass, llvmpipe, 256x256)");
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  const unsigned char colors[3][3] = { { 200, 60, 40 }, { 40, 120, 200 }, { 40, 160, 60 } };
  int k = 0;
  for (const char* f : { "face", "vertex", "fragment" })
  {
    vtkPlot* line = AddSeries(chart, vtkChart::LINE, Curve(rows, "sphere", f, WeightingFor(f)),
      std::string(f) + " (" + WeightingFor(f) + ")");
    line->SetColor(colors[k][0], colors[k][1], colors[k][2], 255);
    line->SetWidth(2.0);
    if (auto* pts = vtkPlotPoints::SafeDownCast(line))
    {
      pts->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      pts->SetMarkerSize(7.0);
    }
    ++k;
  }
  std::vector<const Row*> all;
  for (const Row& r : rows)
  {
    if (r.Surface == "sphere" && r.Effects == "none" && r.Renderer == "gpu-pass" &&
      r.Precision == "float")
    {
      all.push_back(&r);
    }
  }
  vtkPlot* p = AddSeries(
    chart, vtkChart::POINTS, Pareto(all), "Pareto front (every GPU sphere configuration)");
  p->SetColor(0, 0, 0, 255);
  if (auto* pts = vtkPlotPoints::SafeDownCast(p))
  {
    pts->SetMarkerStyle(vtkPlotPoints::SQUARE);
    pts->SetMarkerSize(12.0);
  }
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  bottom->SetTitle("total time per configuration (normals + BVH + rays + draw), ms, log");
  bottom->SetLogScale(true);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  left->SetTitle("RMSE against the analytic truth ([0,1] radiance), log");
  left->SetLogScale(true);
  view->GetRenderWindow()->Render();
  WritePNG(view->GetRenderWindow(), path);
}

std::string CsvHeader()
{
  return "surface,renderer,frequency,weighting,precision,triangles,effects,reference,rmse,max_abs,"
         "rmse_interior,max_interior,rmse_silhouette,max_silhouette,interior_px,silhouette_px,"
         "normals_ms,bvh_ms,rays_ms,draw_ms,total_ms,first_frame_ms";
}

std::string CsvRow(const Row& r)
{
  std::ostringstream s;
  s.precision(6);
  s << r.Surface << "," << r.Renderer << "," << r.Frequency << "," << r.Weighting << ","
    << r.Precision << "," << r.Triangles << "," << r.Effects << "," << r.Reference << "," << r.RMSE
    << "," << r.Max << "," << r.InteriorRMSE << "," << r.InteriorMax << "," << r.SilhouetteRMSE
    << "," << r.SilhouetteMax << "," << r.InteriorPixels << "," << r.SilhouettePixels << ","
    << r.NormalsMs << "," << r.BVHMs << "," << r.RaysMs << "," << r.DrawMs << "," << r.TotalMs()
    << "," << r.FirstFrameMs;
  return s.str();
}

std::string MdRow(const Row& r)
{
  char b[512];
  std::snprintf(b, sizeof(b),
    "| %s | %s | %s | %s | %s | %lld | %s | %.4f | %.3f | %.4f | %.3f | %.4f | %.3f | %.3f | %.3f "
    "| %.3f | %.3f | %.3f |\n",
    r.Surface.c_str(), r.Renderer.c_str(), r.Frequency.c_str(), r.Weighting.c_str(),
    r.Precision.c_str(), r.Triangles, r.Effects.c_str(), r.RMSE, r.Max, r.InteriorRMSE,
    r.InteriorMax, r.SilhouetteRMSE, r.SilhouetteMax, r.NormalsMs, r.BVHMs, r.RaysMs, r.DrawMs,
    r.TotalMs());
  return b;
}

/// "Vertex at N triangles reaches Fragment's error at M triangles for X% of its time": the finest
/// level of `b` whose error some level of `a` reaches, and the cheapest such level of `a`.
std::string Reach(const std::vector<Row>& rows, const std::string& surface, const std::string& a,
  const std::string& b)
{
  const std::vector<const Row*> ca = Curve(rows, surface, a, WeightingFor(a));
  const std::vector<const Row*> cb = Curve(rows, surface, b, WeightingFor(b));
  if (ca.empty() || cb.empty())
  {
    return surface + ": no data.";
  }
  const Row* bestA = nullptr;
  const Row* bestB = nullptr;
  for (const Row* rb : cb)
  {
    if (rb->RMSE < 2.0 * QuantisationFloor())
    {
      continue; // within a factor 2 of the 8-bit floor: rounding, not shading, decides
    }
    const Row* cheapest = nullptr;
    for (const Row* ra : ca)
    {
      if (ra->RMSE <= rb->RMSE && (!cheapest || ra->TotalMs() < cheapest->TotalMs()))
      {
        cheapest = ra;
      }
    }
    if (cheapest)
    {
      bestA = cheapest;
      bestB = rb;
    }
  }
  char s[768];
  if (!bestA)
  {
    std::snprintf(s, sizeof(s),
      "%s: %s never reaches a %s error above twice the 8-bit floor (coarsest: RMSE %.4f at %lld "
      "triangles) in the measured range; its best is RMSE %.4f at %lld triangles.",
      surface.c_str(), a.c_str(), b.c_str(), cb.front()->RMSE, cb.front()->Triangles,
      ca.back()->RMSE, ca.back()->Triangles);
    return s;
  }
  std::snprintf(s, sizeof(s),
    "%s: %s at %lld triangles (RMSE %.4f, %.2f ms) reaches %s's error at %lld triangles "
    "(RMSE %.4f, %.2f ms) for %.0f%% of its time; that is the finest %s level above twice the "
    "8-bit floor it matches (%s goes down to RMSE %.4f at %lld triangles, %s to %.4f).",
    surface.c_str(), a.c_str(), bestA->Triangles, bestA->RMSE, bestA->TotalMs(), b.c_str(),
    bestB->Triangles, bestB->RMSE, bestB->TotalMs(), 100.0 * bestA->TotalMs() / bestB->TotalMs(),
    b.c_str(), b.c_str(), cb.back()->RMSE, cb.back()->Triangles, a.c_str(), ca.back()->RMSE);
  return s;
}

/// The triangle count above which `a` costs more per frame than `b` (same weighting rules).
std::string Crossover(const std::vector<Row>& rows, const std::string& surface,
  const std::string& a, const std::string& b)
{
  const std::vector<const Row*> ca = Curve(rows, surface, a, WeightingFor(a));
  for (const Row* ra : ca)
  {
    const Row* rb = Find(rows, surface, b, WeightingFor(b), ra->Triangles);
    if (rb && ra->DrawMs > rb->DrawMs && ra->Triangles >= 10000)
    {
      char s[512];
      std::snprintf(s, sizeof(s),
        "%s: from %lld triangles on, %s draws slower than %s (%.2f against %.2f ms a frame): "
        "per-vertex shading then costs more than per-pixel shading at %dx%d.",
        surface.c_str(), ra->Triangles, a.c_str(), b.c_str(), ra->DrawMs, rb->DrawMs, kSize, kSize);
      return s;
    }
  }
  return surface + ": " + a + " draws no slower than " + b + " at any measured level.";
}

std::string Verdict(const std::vector<Row>& rows, const std::vector<std::string>& surfaces)
{
  std::ostringstream v;
  for (const std::string& s : surfaces)
  {
    v << "- " << Reach(rows, s, "vertex", "fragment") << "\n";
    v << "- " << Reach(rows, s, "face", "fragment") << "\n";
  }
  v << "- " << Crossover(rows, "sphere", "vertex", "fragment") << "\n";
  // Pareto front of each surface: which frequencies it holds.
  for (const std::string& s : surfaces)
  {
    std::vector<const Row*> all;
    for (const Row& r : rows)
    {
      if (r.Surface == s && r.Effects == "none" && r.Renderer == "gpu-pass")
      {
        all.push_back(&r);
      }
    }
    const std::vector<const Row*> front = Pareto(all);
    std::map<std::string, int> count;
    for (const Row* r : front)
    {
      ++count[r->Frequency];
    }
    if (front.empty())
    {
      continue;
    }
    v << "- " << s << ": the Pareto front (GPU, every weighting) has " << front.size()
      << " configurations: " << count["face"] << " face, " << count["vertex"] << " vertex, "
      << count["fragment"] << " fragment; the most accurate is " << front.back()->Frequency << "/"
      << front.back()->Weighting << " at " << front.back()->Triangles << " triangles (RMSE "
      << Fmt("%.4f", front.back()->RMSE) << ", " << Fmt("%.2f", front.back()->TotalMs())
      << " ms).\n";
  }
  // The best weighting per surface for Vertex and Fragment, at the finest level whose
  // area-weighted interior error is still at least 3 times the 8-bit floor (finer levels are all
  // at the floor).
  for (const std::string& s : surfaces)
  {
    for (const char* f : { "vertex", "fragment" })
    {
      long long finest = 0;
      for (const Row* r : Curve(rows, s, f, "area"))
      {
        if (!finest || r->InteriorRMSE >= 3.0 * QuantisationFloor())
        {
          finest = r->Triangles;
        }
      }
      const Row* best = nullptr;
      const Row* worst = nullptr;
      for (int w : kWeightings)
      {
        const Row* r = Find(rows, s, f, Lower(vtkVertexNormals::GetWeightingAsString(w)), finest);
        if (r && (!best || r->InteriorRMSE < best->InteriorRMSE))
        {
          best = r;
        }
        if (r && (!worst || r->InteriorRMSE > worst->InteriorRMSE))
        {
          worst = r;
        }
      }
      if (best && worst)
      {
        v << "- " << s << ", " << f << " at " << finest << " triangles: best weighting "
          << best->Weighting << " (interior RMSE " << Fmt("%.5f", best->InteriorRMSE) << "), worst "
          << worst->Weighting << " (" << Fmt("%.5f", worst->InteriorRMSE) << ").\n";
      }
    }
  }
  // Float against double (sphere, Fragment, area weighting, finest level with all three).
  {
    long long finest = 0;
    for (const Row& r : rows)
    {
      if (r.Surface == "sphere" && r.Precision == "double-points")
      {
        finest = std::max(finest, r.Triangles);
      }
    }
    const Row* gpu = Find(rows, "sphere", "fragment", "area", finest);
    const Row* cpu = nullptr;
    const Row* dp = nullptr;
    for (const Row& r : rows)
    {
      if (r.Surface == "sphere" && r.Triangles == finest && r.Frequency == "fragment")
      {
        if (r.Precision == "double" && r.Renderer == "cpu-reference")
        {
          cpu = &r;
        }
        if (r.Precision == "double-points")
        {
          dp = &r;
        }
      }
    }
    if (gpu && cpu && dp)
    {
      v << "- precision (sphere, fragment, " << finest << " triangles): GPU float RMSE "
        << Fmt("%.5f", gpu->RMSE) << " (interior " << Fmt("%.5f", gpu->InteriorRMSE)
        << "), CPU double " << Fmt("%.5f", cpu->RMSE) << " (interior "
        << Fmt("%.5f", cpu->InteriorRMSE) << ", no 8-bit rounding; the 8-bit floor is "
        << Fmt("%.5f", QuantisationFloor()) << "); normals from double points: RMSE "
        << Fmt("%.5f", dp->RMSE) << ", normals " << Fmt("%.2f", dp->NormalsMs) << " ms against "
        << Fmt("%.2f", gpu->NormalsMs) << " ms from float points.\n";
    }
  }
  // Shadows and AO (falloff scene, GPU pass and CPU reference, Fragment, finest level).
  {
    long long finest = 0;
    for (const Row& r : rows)
    {
      if (r.Surface == "falloff")
      {
        finest = std::max(finest, r.Triangles);
      }
    }
    const Row* e[3] = { nullptr, nullptr, nullptr };
    const Row* g[3] = { nullptr, nullptr, nullptr };
    for (const Row& r : rows)
    {
      if (r.Surface == "falloff" && r.Triangles == finest && r.Frequency == "fragment")
      {
        const int k = r.Effects == "none" ? 0 : (r.Effects == "shadows" ? 1 : 2);
        (r.Renderer == "cpu-reference" ? e : g)[k] = &r;
      }
    }
    if (g[0] && g[1] && g[2])
    {
      v << "- falloff scene (GPU pass, fragment, " << finest << " triangles): a frame is "
        << Fmt("%.1f", g[0]->DrawMs) << " ms without effects; with shadows "
        << Fmt("%.1f", g[1]->DrawMs) << " ms draw + " << Fmt("%.1f", g[1]->RaysMs)
        << " ms of rays (BVH " << Fmt("%.1f", g[1]->BVHMs) << " ms, once), RMSE "
        << Fmt("%.5f", g[1]->RMSE) << " (interior " << Fmt("%.5f", g[1]->InteriorRMSE)
        << ") against the exact shadows; with shadows and AO " << Fmt("%.1f", g[2]->DrawMs) << " + "
        << Fmt("%.1f", g[2]->RaysMs) << " ms.\n";
    }
    if (e[0] && e[1] && e[2])
    {
      v << "- falloff scene (CPU reference, fragment, " << finest << " triangles): rays "
        << Fmt("%.1f", e[0]->RaysMs) << " ms without effects, " << Fmt("%.1f", e[1]->RaysMs)
        << " ms with shadows (" << Fmt("%.1f", e[1]->RaysMs / e[0]->RaysMs) << "x), "
        << Fmt("%.1f", e[2]->RaysMs) << " ms with shadows and AO ("
        << Fmt("%.1f", e[2]->RaysMs / e[0]->RaysMs) << "x); BVH " << Fmt("%.1f", e[0]->BVHMs)
        << " ms; RMSE against the analytic truth " << Fmt("%.5f", e[0]->RMSE) << " (interior "
        << Fmt("%.5f", e[0]->InteriorRMSE) << ") without and " << Fmt("%.5f", e[1]->RMSE)
        << " (interior " << Fmt("%.5f", e[1]->InteriorRMSE) << ") with exact shadows.\n";
    }
  }
  return v.str();
}

} // namespace

int main(int argc, char* argv[])
{
  std::string out = "shading-study";
  StudyMode mode = StudyMode::Quick;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
    {
      out = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--full"))
    {
      mode = StudyMode::Full;
    }
    else if (!std::strcmp(argv[i], "--smoke"))
    {
      mode = StudyMode::Smoke;
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--out DIR] [--full | --smoke]\n", argv[0]);
      return 2;
    }
  }
  ::mkdir(out.c_str(), 0755);
  struct stat st;
  if (::stat(out.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
  {
    std::fprintf(stderr, "vtkshading-study: cannot create output folder '%s'\n", out.c_str());
    return 1;
  }
  const double wallStart = NowMs();
  void* display = vtkshade::OpenDisplay();
  if (!display)
  {
    std::fprintf(stderr, "vtkshading-study: no X display (run it under xvfb-run -a)\n");
    return 1;
  }

  // Part 1: the vertex normals.
  const std::string normalsMd = RunNormalsStudy(out, mode);

  // Part 2: the shading study.
  auto studyHolder = std::unique_ptr<Study>(new Study);
  Study& study = *studyHolder;
  study.Mode = mode;
  // Tessellation levels n: the sphere and ellipsoid have 2 n (n/2 - 1) triangles, the torus n^2.
  std::vector<int> levels = { 10, 20, 40, 80, 160, 320, 640 };
  std::vector<int> extra = { 1000 }; // quick: the ~1M-triangle level on the sphere only
  std::vector<int> falloffLevels = { 10, 20, 40, 80, 160, 320 };
  int bunnySubdiv = 3; // rows up to 3 Loop subdivisions; the reference has one more
  std::vector<long long> bunnyDecimated = { 100, 400, 1600 };
  study.Frames = 7;
  if (mode == StudyMode::Full)
  {
    levels = { 10, 20, 40, 80, 160, 320, 640, 1000, 1414 };
    extra.clear();
    falloffLevels.push_back(640);
    bunnySubdiv = 4;
    study.Frames = 9;
  }
  else if (mode == StudyMode::Smoke)
  {
    levels = { 10, 20, 40 };
    extra.clear();
    falloffLevels = { 10, 20 };
    bunnySubdiv = 0;
    bunnyDecimated = { 400, 1600 };
    study.Frames = 3;
  }
  const std::vector<std::string> surfaces = { "sphere", "torus", "ellipsoid" };
  const int aoSamples = 16;

  // Plan (for the progress line).
  for (const std::string& s : surfaces)
  {
    for (int n : levels)
    {
      study.Bar.Plan(static_cast<long long>(n) * n, false, 9);
    }
  }
  for (int n : extra)
  {
    study.Bar.Plan(static_cast<long long>(n) * n, false, 9);
  }
  vtkSmartPointer<vtkPolyData> bunny = Bunny();
  const long long bunnyTris = bunny->GetNumberOfPolys();
  for (long long t : bunnyDecimated)
  {
    study.Bar.Plan(t, false, 9);
  }
  for (int k = 0; k <= bunnySubdiv; ++k)
  {
    study.Bar.Plan(bunnyTris << (2 * k), false, 9);
  }
  for (int n : falloffLevels)
  {
    study.Bar.Plan(static_cast<long long>(n) * n * 3 / 2, false, 9);
    study.Bar.Plan(static_cast<long long>(n) * n * 3 / 2, true, 9);
  }
  for (int n : levels)
  {
    study.Bar.Plan(static_cast<long long>(n) * n, true, 1);
    study.Bar.Plan(static_cast<long long>(n) * n, false, 1);
  }
  study.Bar.Begin();
  const std::string glRenderer = study.Gpu.GLRenderer();

  // Analytic surfaces.
  const std::vector<int> allFreqs = { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX,
    vtkBlinnPhongPass::FRAGMENT };
  const std::vector<int> allWeightings(kWeightings, kWeightings + 4);
  std::map<std::string, Frame> truths;
  double truthMs = 0.0;
  for (const std::string& s : surfaces)
  {
    const SceneSpec spec = AnalyticSpec(s);
    const double t0 = NowMs();
    truths[s] = FromTruth(RenderTruth(TruthScene(spec, false), spec.View, kSize, kSize));
    truthMs += NowMs() - t0;
    for (int n : levels)
    {
      vtkSmartPointer<vtkPolyData> mesh = AnalyticMesh(s, n);
      study.GpuLevel(spec, mesh, truths[s], "analytic", allWeightings, allFreqs);
    }
    if (s == "sphere")
    {
      for (int n : extra)
      {
        vtkSmartPointer<vtkPolyData> mesh = AnalyticMesh(s, n);
        study.GpuLevel(spec, mesh, truths[s], "analytic", allWeightings, allFreqs);
      }
    }
  }

  // The bunny: decimated, as shipped, then Loop-subdivided; the reference is the Fragment image
  // (area weighting) of one subdivision more than the finest row.
  {
    const SceneSpec spec = BunnySpec(bunny);
    vtkSmartPointer<vtkPolyData> finest = Subdivide(bunny, bunnySubdiv + 1);
    study.Gpu.SetScene(spec);
    study.Gpu.SetMeshes(
      { WithNormals(finest, vtkVertexNormals::AREA, nullptr, 1) }, spec.Materials);
    double d0, d1;
    const Frame reference = study.Gpu.Render(vtkBlinnPhongPass::FRAGMENT, 1, d0, d1);
    const std::string refName = "loop" + std::to_string(bunnySubdiv + 1) + "-fragment-" +
      std::to_string(finest->GetNumberOfPolys());
    std::vector<vtkSmartPointer<vtkPolyData>> meshes;
    for (long long t : bunnyDecimated)
    {
      meshes.push_back(Decimate(bunny, t));
    }
    meshes.push_back(bunny);
    for (int k = 1; k <= bunnySubdiv; ++k)
    {
      meshes.push_back(Subdivide(bunny, k));
    }
    for (auto& m : meshes)
    {
      study.GpuLevel(spec, m, reference, refName, allWeightings, allFreqs);
    }
  }

  // The falloff scene: the GPU pass and the CPU reference, each without effects, with shadows,
  // and with shadows and AO. Truth: analytic plane and sphere, analytic shadows; AO rows against
  // the CPU reference's Fragment image with shadows and AO at the finest level.
  {
    const SceneSpec spec = FalloffSpec();
    const Frame truthPlain =
      FromTruth(RenderTruth(TruthScene(spec, false), spec.View, kSize, kSize));
    const Frame truthShadow =
      FromTruth(RenderTruth(TruthScene(spec, true), spec.View, kSize, kSize));
    std::vector<std::vector<vtkSmartPointer<vtkPolyData>>> levelMeshes;
    for (int n : falloffLevels)
    {
      std::vector<vtkSmartPointer<vtkPolyData>> m = FalloffMeshes(n);
      for (auto& pd : m)
      {
        pd = WithNormals(pd, vtkVertexNormals::AREA, nullptr, 1);
      }
      levelMeshes.push_back(m);
    }
    auto raw = [](const std::vector<vtkSmartPointer<vtkPolyData>>& m)
    {
      std::vector<vtkPolyData*> r;
      for (auto& pd : m)
      {
        r.push_back(pd);
      }
      return r;
    };
    double b0, r0;
    const Frame aoReference = RenderReference(
      spec, raw(levelMeshes.back()), vtkBlinnPhongPass::FRAGMENT, true, aoSamples, b0, r0);
    long long finestTris = 0;
    for (auto& pd : levelMeshes.back())
    {
      finestTris += pd->GetNumberOfPolys();
    }
    const std::string aoRef = "cpu-fragment-shadows+ao-" + std::to_string(finestTris);
    study.Gpu.SetScene(spec);
    for (size_t li = 0; li < levelMeshes.size(); ++li)
    {
      const std::vector<vtkPolyData*> meshes = raw(levelMeshes[li]);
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
      // Each renderer without effects, with shadows, then with shadows and AO: the GPU pass
      // (Embree visibility at the frequency) and the CPU reference.
      for (const bool gpu : { true, false })
      {
        for (int effect = 0; effect < 3; ++effect)
        {
          if (gpu)
          {
            study.Gpu.SetEffects(effect > 0, effect == 2 ? aoSamples : 0);
          }
          for (int f : allFreqs)
          {
            Row r;
            r.Surface = "falloff";
            r.Renderer = gpu ? "gpu-pass" : "cpu-reference";
            r.Frequency = FrequencyName(f);
            r.Weighting = f == vtkBlinnPhongPass::FACE ? "face" : "area";
            r.Precision = gpu ? "float" : "double";
            r.Triangles = tris;
            r.Effects = effect == 0 ? "none" : (effect == 1 ? "shadows" : "shadows+ao");
            r.Reference = effect == 2 ? aoRef : (effect == 1 ? "analytic-shadows" : "analytic");
            r.NormalsMs = f == vtkBlinnPhongPass::FACE ? 0.0 : normalsMs;
            const Frame fr = gpu
              ? study.Gpu.Render(f, study.Frames, r.DrawMs, r.FirstFrameMs, &r.BVHMs, &r.RaysMs)
              : RenderReference(
                  spec, meshes, f, effect > 0, effect == 2 ? aoSamples : 0, r.BVHMs, r.RaysMs);
            SetError(
              r, Compare(effect == 0 ? truthPlain : (effect == 1 ? truthShadow : aoReference), fr));
            study.Rows.push_back(r);
            study.Bar.Done(r);
          }
        }
      }
      study.Gpu.SetEffects(false, 0);
    }
  }

  // Float against double on the sphere at Fragment frequency: the CPU reference (double) and
  // the GPU pass with normals computed from double points.
  {
    const SceneSpec spec = AnalyticSpec("sphere");
    study.Gpu.SetScene(spec);
    for (int n : levels)
    {
      vtkSmartPointer<vtkPolyData> mesh = AnalyticMesh("sphere", n);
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
      const Frame fr =
        RenderReference(spec, { pd }, vtkBlinnPhongPass::FRAGMENT, false, 0, r.BVHMs, r.RaysMs);
      SetError(r, Compare(truths["sphere"], fr));
      study.Rows.push_back(r);
      study.Bar.Done(r);

      vtkSmartPointer<vtkPolyData> dmesh = DoublePoints(mesh);
      Row g = r;
      g.Renderer = "gpu-pass";
      g.Precision = "double-points";
      g.BVHMs = g.RaysMs = 0.0;
      vtkSmartPointer<vtkPolyData> dpd =
        WithNormals(dmesh, vtkVertexNormals::AREA, &g.NormalsMs, 3);
      study.Gpu.SetMeshes({ dpd }, spec.Materials);
      const Frame gf =
        study.Gpu.Render(vtkBlinnPhongPass::FRAGMENT, study.Frames, g.DrawMs, g.FirstFrameMs);
      SetError(g, Compare(truths["sphere"], gf));
      study.Rows.push_back(g);
      study.Bar.Done(g);
    }
  }
  std::fprintf(stderr, "\n");

  // Outputs.
  std::vector<int> figLevels(levels.begin(), levels.begin() + std::min<size_t>(3, levels.size()));
  WriteFigure8(study.Rows, figLevels, out + "/figure8.png");
  WritePlot(study.Rows, out + "/error_vs_time.png");

  std::ofstream csv(out + "/results.csv");
  csv << CsvHeader() << "\n";
  for (const Row& r : study.Rows)
  {
    csv << CsvRow(r) << "\n";
  }
  csv.close();

  const double wallS = (NowMs() - wallStart) / 1000.0;
  const std::string verdict = Verdict(study.Rows, surfaces);
  std::ostringstream md;
  const char* modeName =
    mode == StudyMode::Full ? "full" : (mode == StudyMode::Smoke ? "smoke" : "quick");
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M", std::localtime(&now));
  md << "# vtkShading accuracy-cost study\n\n"
     << "- mode: " << modeName << ", " << study.Rows.size() << " configurations, wall time "
     << Fmt("%.0f", wallS) << " s (" << date << ")\n"
     << "- OpenGL renderer: " << glRenderer << "\n"
     << "- CPU: " << vtkShadingTest::CPUModel() << " ("
     << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads, SMP " << vtkSMPTools::GetBackend()
     << ")\n"
     << "- images: " << kSize << "x" << kSize << ", one sample per pixel; truth images "
     << Fmt("%.0f", truthMs) << " ms for the three analytic surfaces\n\n"
     << "## Verdict\n\n"
     << "Computed from the table below (GPU pass; Face uses face normals, Vertex and Fragment "
        "the area-weighted vertex normals unless stated):\n\n"
     << verdict << "\n"
     << "## Method\n\n"
     << "- Truth (sphere, torus, ellipsoid, falloff scene): "
        "`Examples/Study/vtkShadingStudyTruth.h`, "
        "one exact ray per pixel centre of the same VTK perspective camera, the exact surface "
        "point and normal (torus: bracketed sign change of its distance function, then "
        "bisection) and an independent double-precision Blinn-Phong evaluation (no "
        "vtkBlinnPhongCore.h, no Embree); the falloff scene's shadows are exact segment tests "
        "against the analytic sphere.\n"
     << "- Error: `Examples/Study/vtkShadingStudyMetrics.h`. RMSE and max absolute error over the "
        "RGB channels in [0, 1] radiance; *silhouette* pixels are those whose coverage differs "
        "from the truth's or that lie within 1 px of the truth's silhouette; *interior* pixels are "
        "covered in both; the overall figures cover both sets. GPU coverage: any non-black pixel "
        "(black background; the ambient term keeps every surface pixel at least "
        "ka Ia = 0.06 > 1/255).\n"
     << "- 8-bit floor: the GPU images are 8-bit, so even a perfect image has an RMSE of about "
        "1/(255 sqrt 12) = "
     << Fmt("%.5f", QuantisationFloor())
     << " against the truth; the CPU reference's images are floats and have no such floor.\n"
     << "- Bunny: no analytic truth; the reference is the GPU Fragment image (area weighting) of "
        "the bunny after "
     << bunnySubdiv + 1
     << " Loop subdivisions (vtkLoopSubdivisionFilter), so its error mixes shading and the "
        "geometric difference between a decimated/subdivided mesh and that limit surface. Coarser "
        "levels come from vtkQuadricDecimation.\n"
     << "- Falloff scene (unit sphere on a 6x6 plane, point light at (1.8, -1, 2.6), 1/r^2): the "
        "GPU pass (float; shadows via vtkRenderer::UseShadows, AO via "
        "SetAmbientOcclusionSamples, Embree visibility at the shading frequency) and the CPU "
        "reference renderer (Embree, double; `renderer` = cpu-reference) each render it without "
        "effects, with shadows and with shadows and AO. Rows without effects and with shadows are "
        "compared with the analytic truth (with exact shadows); AO has no analytic truth here, so "
        "shadows+ao rows ("
     << aoSamples
     << " AO rays per shading point, length 1) are compared with the CPU Fragment shadows+ao "
        "image of the finest level (its own row is therefore 0 by construction).\n"
     << "- Time: normals_ms = vtkVertexNormals (fresh filter, median of 3; 0 for Face, which uses "
        "face normals); bvh_ms = Embree scene build (ReferenceRenderer::SetScene; for the GPU "
        "pass its GetLastBVHBuildTime() when the geometry was built); rays_ms = "
        "ReferenceRenderer::Render (all primary, shadow and AO rays and shading) or the GPU "
        "pass's CPU ray stage (GetLastRayTime(), median); draw_ms = "
        "median of "
     << study.Frames
     << " frames of vtkRenderWindow::Render() followed by a read-back of the pixels (which waits "
        "for the GPU), after one untimed warm-up frame (first_frame_ms in the CSV: upload and "
        "shader build); total_ms = the sum.\n"
     << "- Precision: the GPU pass computes in float; `cpu-reference`/`double` rows render the "
        "same sphere in double on the CPU; `double-points` rows compute the vertex normals from "
        "double-precision points (the mesh generator's points are float).\n\n"
     << normalsMd << "\n"
     << "# Shading: error against the truth and time\n\n"
     << "| surface | renderer | freq | weighting | precision | triangles | effects | RMSE | max | "
        "RMSE int | max int | RMSE sil | max sil | normals ms | BVH ms | rays ms | draw ms | "
        "total ms |\n"
     << "|---|---|---|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : study.Rows)
  {
    md << MdRow(r);
  }
  md << "\nThe same figures, with pixel counts and first-frame times, are in `results.csv`. "
        "`figure8.png`: Face / Vertex / Fragment on the sphere at the three coarsest levels. "
        "`error_vs_time.png`: RMSE against total time on the sphere.\n";
  std::ofstream(out + "/report.md") << md.str();

  std::printf("## Verdict\n\n%s\n", verdict.c_str());
  std::printf("study: %zu configurations in %.0f s\n", study.Rows.size(), wallS);
  studyHolder.reset(); // its render window goes before the display connection
  vtkshade::CloseDisplay(display);
  char real[4096];
  std::printf("%s\n", realpath(out.c_str(), real) ? real : out.c_str());
  return 0;
}
