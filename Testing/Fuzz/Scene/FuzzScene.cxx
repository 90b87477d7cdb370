// SPDX-License-Identifier: BSD-3-Clause
// Fuzz harness 2: bytes -> a scene (meshes with hard coordinates and ids, lights, materials,
// ambient, background, shadows and AO settings, camera, image size) -> the CPU reference renderer
// and the ray service (batched primary rays, shading points, visibility), and, one case in
// eight, the same kind of scene through a vtkRenderer -> vtkShadingReferenceRenderer.
//
// The promise checked: no crash, no Embree assertion, no uncaught exception; every pixel in
// [0, 1] (never NaN), every id in range; a scene the service refuses leaves it without one;
// every visibility value in [0, 1]; every hit's barycentrics finite.
#include "vtkShadingFuzzInput.h"

#include "vtkShadingReference.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShadingReferenceRenderer.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

using vtkShadingFuzz::Input;
using vtkShadingFuzz::InRange;
using namespace vtkShadingCore;

namespace
{

glm::dvec3 Vec(Input& in, double range = 4.0)
{
  const double x = in.Double(range), y = in.Double(range);
  return { x, y, in.Double(range) };
}

ReferenceMesh Mesh(Input& in)
{
  ReferenceMesh m;
  const int n = static_cast<int>(in.Int(0, 24));
  const glm::dvec3 offset = in.OneIn(4) ? Vec(in, 1e20) : glm::dvec3(0.0);
  for (int i = 0; i < n; ++i)
  {
    m.Points.push_back(offset + Vec(in));
    m.Normals.push_back(in.OneIn(3) ? glm::dvec3(0.0) : Vec(in, 1.0));
  }
  if (!m.Normals.empty() && in.OneIn(32))
  {
    m.Normals.pop_back(); // one normal short (refused with an error)
  }
  const int t = static_cast<int>(in.Int(0, 32));
  for (int k = 0; k < t; ++k)
  {
    const long long hi = in.OneIn(32) ? n + 2 : std::max(0, n - 1);
    m.Triangles.emplace_back(static_cast<uint32_t>(in.Int(0, hi)),
      static_cast<uint32_t>(in.Int(0, hi)), static_cast<uint32_t>(in.Int(0, hi)));
  }
  m.Material.Ambient = Vec(in, 1.0);
  m.Material.Diffuse = Vec(in, 1.0);
  m.Material.Specular = Vec(in, 1.0);
  m.Material.Power = in.Double(200.0);
  return m;
}

BlinnPhongLight Light(Input& in)
{
  BlinnPhongLight l;
  l.Positional = in.Bool();
  l.Position = Vec(in, 10.0);
  l.ToLight = Vec(in, 1.0);
  l.DiffuseI = Vec(in, 2.0);
  l.SpecularI = Vec(in, 2.0);
  l.Mode = in.Bool() ? Falloff::VTKAttenuation : Falloff::InverseSquare;
  l.Attenuation = Vec(in, 1.0);
  l.Spot = in.Bool();
  l.CosCone = in.Double(1.0);
  l.SpotExponent = in.Double(10.0);
  l.SpotDirection = Vec(in, 1.0);
  l.ShadowAttenuation = in.Double(1.0);
  return l;
}

ReferenceScene Scene(Input& in)
{
  ReferenceScene s;
  const int meshes = static_cast<int>(in.Int(0, 3));
  for (int k = 0; k < meshes; ++k)
  {
    s.Meshes.push_back(Mesh(in));
  }
  const int lights = static_cast<int>(in.Int(0, in.OneIn(16) ? 70 : 3));
  for (int k = 0; k < lights; ++k)
  {
    s.Lights.push_back(Light(in));
  }
  s.Ambient = Vec(in, 1.0);
  s.Background = Vec(in, 2.0);
  s.Terms.Ambient = !in.OneIn(4);
  s.Terms.Diffuse = !in.OneIn(4);
  s.Terms.Specular = !in.OneIn(4);
  s.MinDistance = in.OneIn(2) ? kDefaultMinDistance : in.Double(1.0);
  s.Shadows = in.Bool();
  s.AOSamples = static_cast<int>(in.Int(0, 8));
  s.AODistance = in.Double(4.0);
  return s;
}

ReferenceCamera Camera(Input& in)
{
  ReferenceCamera c;
  c.Position = in.OneIn(4) ? Vec(in, 1e19) : glm::dvec3(0.0, 0.0, 6.0) + Vec(in, 2.0);
  c.FocalPoint = in.OneIn(4) ? Vec(in) : glm::dvec3(0.0);
  c.ViewUp = in.OneIn(4) ? Vec(in) : glm::dvec3(0.0, 1.0, 0.0);
  c.ViewAngle = in.OneIn(4) ? in.Double(200.0) : 30.0;
  return c;
}

// An image side: small, or (huge) one of a pair whose product is over the reference's limit, so
// that it must be refused rather than rendered for minutes.
int Size(Input& in, bool huge, int lo, int hi)
{
  return static_cast<int>(huge ? in.Int(1 << 14, std::numeric_limits<int>::max()) : in.Int(lo, hi));
}

void CheckImage(const ReferenceImage& img, int width, int height, const RayService& rays)
{
  if (!img.Error.empty())
  {
    VTKSHADING_FUZZ_CHECK(img.RGB.empty() && img.Width == 0, "a failed render is empty");
    return;
  }
  VTKSHADING_FUZZ_CHECK(
    img.Width == std::max(0, width) && img.Height == std::max(0, height), "image size");
  const size_t n = static_cast<size_t>(img.Width) * img.Height;
  VTKSHADING_FUZZ_CHECK(img.RGB.size() == 3 * n && img.Triangle.size() == n, "buffer sizes");
  for (const float v : img.RGB)
  {
    VTKSHADING_FUZZ_CHECK(InRange(v, 0.0, 1.0), "pixel in [0, 1]");
  }
  for (size_t p = 0; p < n; ++p)
  {
    VTKSHADING_FUZZ_CHECK(
      img.Triangle[p] >= -1 && img.Triangle[p] < rays.GetNumberOfTriangles(), "triangle id");
  }
}

// The ray service's own queries on random points and rays.
void ProbeRays(Input& in, const RayService& rays)
{
  const size_t n = static_cast<size_t>(in.Int(0, 8));
  std::vector<glm::dvec3> origins, directions;
  for (size_t i = 0; i < n; ++i)
  {
    origins.push_back(in.OneIn(3) ? Vec(in, 1e19) : Vec(in, 8.0));
    directions.push_back(Vec(in, 1.0));
  }
  std::vector<PrimaryHit> hits(n);
  RayCounts counts;
  rays.TracePrimary(origins.data(), directions.data(), n, hits.data(), counts);
  std::vector<ShadePoint> points;
  for (const PrimaryHit& h : hits)
  {
    VTKSHADING_FUZZ_CHECK(h.Mesh < static_cast<int32_t>(rays.GetScene().Meshes.size()), "mesh");
    if (h.Mesh >= 0)
    {
      VTKSHADING_FUZZ_CHECK(std::isfinite(h.B[0]) && std::isfinite(h.B[1]), "barycentrics");
      points.push_back(rays.FragmentShadePoint(h, origins[0], points.size()));
    }
  }
  for (int k = static_cast<int>(in.Int(0, 4)); k > 0; --k)
  {
    ShadePoint sp;
    sp.P = Vec(in, in.OneIn(4) ? 1e20 : 4.0);
    sp.N = Vec(in, 1.0);
    sp.Ng = Vec(in, 1.0);
    sp.Error = Vec(in, 1e-3);
    sp.Key = in.U32();
    points.push_back(sp);
  }
  const int stride = rays.GetVisibilityStride();
  if (points.empty() || stride == 0)
  {
    return;
  }
  std::vector<float> values(points.size() * static_cast<size_t>(stride), -1.0f);
  std::vector<float*> out;
  for (size_t i = 0; i < points.size(); ++i)
  {
    out.push_back(values.data() + i * stride);
  }
  rays.ComputeVisibility(points.data(), out.data(), points.size(), counts);
  for (const float v : values)
  {
    VTKSHADING_FUZZ_CHECK(InRange(v, 0.0, 1.0), "visibility in [0, 1]");
  }
}

// The same kind of scene through VTK: poly data actors, vtkLights, the renderer's ambient,
// background and camera, vtkShadingReferenceRenderer's settings.
void ThroughVTK(Input& in, const ReferenceScene& scene, const ReferenceCamera& cam)
{
  vtkNew<vtkRenderer> ren;
  for (const ReferenceMesh& m : scene.Meshes)
  {
    vtkNew<vtkPolyData> pd;
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkDoubleArray> normals;
    normals->SetNumberOfComponents(3);
    for (size_t i = 0; i < m.Points.size(); ++i)
    {
      pts->InsertNextPoint(m.Points[i].x, m.Points[i].y, m.Points[i].z);
      const glm::dvec3 nv = i < m.Normals.size() ? m.Normals[i] : glm::dvec3(0.0);
      normals->InsertNextTuple3(nv.x, nv.y, nv.z);
    }
    vtkNew<vtkCellArray> polys;
    for (const glm::u32vec3& t : m.Triangles)
    {
      const vtkIdType ids[3] = { t.x, t.y, t.z };
      polys->InsertNextCell(3, ids);
    }
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    if (in.Bool())
    {
      pd->GetPointData()->SetNormals(normals);
    }
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(pd);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->SetScale(in.OneIn(4) ? in.Double(1e19) : 1.0);
    actor->SetPosition(in.OneIn(4) ? in.Double(1e19) : 0.0, 0.0, 0.0);
    actor->GetProperty()->SetDiffuse(in.Double(1.0));
    actor->GetProperty()->SetSpecular(in.Double(1.0));
    actor->GetProperty()->SetSpecularPower(in.Double(200.0));
    ren->AddActor(actor);
  }
  for (const BlinnPhongLight& l : scene.Lights)
  {
    vtkNew<vtkLight> light;
    light->SetPositional(l.Positional);
    light->SetPosition(l.Position.x, l.Position.y, l.Position.z);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    light->SetIntensity(l.DiffuseI.x);
    light->SetConeAngle(in.Double(100.0));
    light->SetShadowAttenuation(l.ShadowAttenuation);
    light->SetLightType(static_cast<int>(in.Int(1, 3)));
    ren->AddLight(light);
  }
  ren->SetAmbient(scene.Ambient.x, scene.Ambient.y, scene.Ambient.z);
  ren->SetBackground(scene.Background.x, scene.Background.y, scene.Background.z);
  ren->SetUseShadows(scene.Shadows);
  vtkCamera* c = ren->GetActiveCamera();
  c->SetPosition(cam.Position.x, cam.Position.y, cam.Position.z);
  c->SetFocalPoint(cam.FocalPoint.x, cam.FocalPoint.y, cam.FocalPoint.z);
  c->SetViewUp(cam.ViewUp.x, cam.ViewUp.y, cam.ViewUp.z);
  c->SetViewAngle(cam.ViewAngle);
  c->SetParallelProjection(in.OneIn(16));

  vtkNew<vtkShadingReferenceRenderer> reference;
  reference->SetFrequency(static_cast<int>(in.Int(-1, 3)));
  reference->SetFalloff(static_cast<int>(in.Int(0, 1)));
  reference->SetAmbientOcclusionSamples(static_cast<int>(in.Int(-1, 4)));
  reference->SetAmbientOcclusionDistance(in.Double(2.0));
  reference->SetShadows(in.Bool());
  const bool huge = in.OneIn(16);
  const int w = Size(in, huge, -2, 8), h = Size(in, huge, -2, 8);
  vtkNew<vtkImageData> image;
  vtkNew<vtkImageData> ids;
  if (reference->Render(ren, w, h, image, ids))
  {
    int dims[3];
    image->GetDimensions(dims);
    VTKSHADING_FUZZ_CHECK(dims[0] == w && dims[1] == h, "image dimensions");
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = (vtkObject::GlobalWarningDisplayOff(), true); // once per process
  (void)quiet;
  // One renderer for the process: its Embree device is created once (as a long-lived pass or
  // filter keeps it), its scene rebuilt for every input.
  static ReferenceRenderer renderer;
  Input in(data, size);
  const bool vtk = in.OneIn(8);
  const ReferenceScene scene = Scene(in);
  const ReferenceCamera camera = Camera(in);
  if (vtk)
  {
    ThroughVTK(in, scene, camera);
    return 0;
  }
  const bool built = renderer.SetScene(scene);
  VTKSHADING_FUZZ_CHECK(built == renderer.GetRayService().HasScene(), "scene state");
  const bool huge = in.OneIn(32);
  const int w = Size(in, huge, -4, 10), h = Size(in, huge, -4, 10);
  const auto frequency = static_cast<ShadingFrequency>(in.Int(0, 2));
  CheckImage(renderer.Render(camera, w, h, frequency), w, h, renderer.GetRayService());
  ProbeRays(in, renderer.GetRayService());
  return 0;
}
