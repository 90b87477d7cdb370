// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingStudyScenes.h"

#include "vtkShadingStudy.h"

#include "vtkBlinnPhongPass.h"
#include "vtkShadingAnalyticMeshes.h"
#include "vtkVertexNormals.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkQuadricDecimation.h"
#include "vtkRenderer.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cctype>

namespace vtkShadingStudy
{

namespace
{
/// A new poly data with the points and polygons of `in` (no point data, no other cells).
vtkSmartPointer<vtkPolyData> PointsAndPolys(vtkPolyData* in)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(in->GetPoints());
  out->SetPolys(in->GetPolys());
  return out;
}
}

//------------------------------------------------------------------------------------------------
// Scene descriptions.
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
// The GPU pass's view of a scene.
void ConfigureRenderer(vtkRenderer* ren, const SceneSpec& s)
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

vtkSmartPointer<vtkActor> MakeActor(vtkPolyData* mesh, const MaterialSpec& m)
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

const char* FrequencyName(int f)
{
  return f == vtkBlinnPhongPass::FACE ? "face"
                                      : (f == vtkBlinnPhongPass::VERTEX ? "vertex" : "fragment");
}

const std::vector<int>& Frequencies()
{
  static const std::vector<int> f = { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX,
    vtkBlinnPhongPass::FRAGMENT };
  return f;
}

const std::vector<int>& Weightings()
{
  static const std::vector<int> w = { vtkVertexNormals::UNIFORM, vtkVertexNormals::AREA,
    vtkVertexNormals::ANGLE, vtkVertexNormals::MAX };
  return w;
}

std::string WeightingName(int weighting)
{
  std::string r(vtkVertexNormals::GetWeightingAsString(weighting));
  for (char& c : r)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return r;
}

//------------------------------------------------------------------------------------------------
// Meshes.
vtkSmartPointer<vtkPolyData> SurfaceMesh(const std::string& surface, int n)
{
  if (surface == "sphere")
  {
    return vtkShadingExamples::Sphere(n, n / 2 + 1).Mesh;
  }
  if (surface == "ellipsoid")
  {
    return vtkShadingExamples::Ellipsoid(n, n / 2 + 1).Mesh;
  }
  return vtkShadingExamples::Torus(n, n / 2).Mesh;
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
  vtkSmartPointer<vtkPolyData> p = PointsAndPolys(tri->GetOutput());
  vtkSmartPointer<vtkPolyData> s = vtkShadingExamples::Sphere(n, n / 2 + 1).Mesh;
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
  return PointsAndPolys(r->GetOutput());
}

vtkSmartPointer<vtkPolyData> Decimate(vtkPolyData* in, long long target)
{
  vtkNew<vtkQuadricDecimation> d;
  d->SetInputData(in);
  d->SetTargetReduction(1.0 - static_cast<double>(target) / in->GetNumberOfPolys());
  d->Update();
  return PointsAndPolys(d->GetOutput());
}

vtkSmartPointer<vtkPolyData> Subdivide(vtkPolyData* in, int times)
{
  vtkNew<vtkLoopSubdivisionFilter> l;
  l->SetInputData(in);
  l->SetNumberOfSubdivisions(times);
  l->Update();
  return PointsAndPolys(l->GetOutput());
}

} // namespace vtkShadingStudy
