// SPDX-License-Identifier: BSD-3-Clause
// See vtkshadeScene.h.
#include "vtkshadeScene.h"

#include "vtkshadeErrors.h"

#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace vtkshade
{
namespace
{

// Prints the progress of a filter in steps of 10%.
struct ProgressPrinter
{
  std::string Label;
  int Printed = -1;

  static void Callback(vtkObject* caller, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<ProgressPrinter*>(clientData);
    const double p = static_cast<vtkAlgorithm*>(caller)->GetProgress();
    const int step = static_cast<int>(std::floor(p * 10.0 + 1e-9));
    if (step > self->Printed)
    {
      self->Printed = step;
      std::cout << self->Label << ": " << 10 * step << "%" << std::endl;
    }
  }
};

// The default light rig, positioned relative to the camera so that the mesh is lit from the
// viewer's side whatever --camera says: a key light (upper left), a fill light (right, low) and a
// rim light (behind, above). Intensities are scaled by the squared distance, so the irradiance
// at the mesh does not depend on its size.
std::vector<Light> DefaultRig(vtkCamera* camera, const double centre[3], double radius)
{
  double dop[3], up[3], right[3];
  camera->GetDirectionOfProjection(dop);
  camera->GetViewUp(up);
  vtkMath::Cross(dop, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, dop, up);
  vtkMath::Normalize(up);
  struct Spec
  {
    double Back, Up, Right, Irradiance;
  };
  const Spec specs[3] = { { 1.0, 0.8, -0.7, 1.4 }, { 0.8, -0.2, 1.0, 0.45 },
    { -1.0, 1.0, 0.3, 0.8 } };
  const double distance = 4.0 * radius;
  std::vector<Light> rig;
  for (const Spec& s : specs)
  {
    double d[3];
    for (int k = 0; k < 3; ++k)
    {
      d[k] = -s.Back * dop[k] + s.Up * up[k] + s.Right * right[k];
    }
    vtkMath::Normalize(d);
    Light l;
    for (int k = 0; k < 3; ++k)
    {
      l.Position[k] = centre[k] + distance * d[k];
      l.Color[k] = 1.0;
    }
    // Irradiance measured at the near side of the bounding sphere.
    l.Intensity = s.Irradiance * (distance - radius) * (distance - radius);
    rig.push_back(l);
  }
  return rig;
}

// The mesh's bounding sphere; fails when it has no extent.
void BoundingSphere(vtkPolyData* mesh, const Options& o, double centre[3], double& radius)
{
  double bounds[6];
  mesh->GetBounds(bounds);
  for (int k = 0; k < 3; ++k)
  {
    centre[k] = 0.5 * (bounds[2 * k] + bounds[2 * k + 1]);
  }
  radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  if (!(radius > 0.0) || !std::isfinite(radius))
  {
    Fail("'" + o.Input + "' has no extent (all its points coincide)");
  }
}

// Adds mesh with a neutral grey material (diffuse colour grey) and the options' specular term.
void AddActor(vtkRenderer* renderer, vtkPolyData* mesh, const Options& o, double grey)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(grey, grey, grey);
  property->SetAmbient(0.1);
  property->SetDiffuse(0.8);
  property->SetSpecular(o.Specular);
  property->SetSpecularColor(1.0, 1.0, 1.0);
  property->SetSpecularPower(std::min(o.SpecularPower, 128.0));
  vtkBlinnPhongPass::SetActorSpecularPower(actor, o.SpecularPower);
  renderer->AddActor(actor);
}

// The ground of --ground: a square grid (kGroundCells^2 quads as triangles, so that vertex and
// face frequencies resolve its shadows too) perpendicular to +y, the view-up FitCamera starts
// from, a gap of 1% of the box's diagonal below the mesh's bounding box, 3x the box's larger
// horizontal extent wide (the diagonal when the box has none), centred under the box; its
// normals point up.
constexpr int kGroundCells = 128;
vtkSmartPointer<vtkPolyData> MakeGround(const double bounds[6])
{
  const double dx = bounds[1] - bounds[0], dy = bounds[3] - bounds[2], dz = bounds[5] - bounds[4];
  const double diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double extent = std::max(dx, dz) > 0.0 ? std::max(dx, dz) : diagonal;
  const double size = 3.0 * extent, step = size / kGroundCells;
  const double x0 = 0.5 * (bounds[0] + bounds[1]) - 0.5 * size;
  const double z0 = 0.5 * (bounds[4] + bounds[5]) - 0.5 * size;
  const double y = bounds[2] - 0.01 * diagonal;
  constexpr int n = kGroundCells + 1;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      points->InsertNextPoint(x0 + i * step, y, z0 + j * step);
      normals->InsertNextTuple3(0.0, 1.0, 0.0);
    }
  }
  vtkNew<vtkCellArray> triangles;
  for (int j = 0; j < kGroundCells; ++j)
  {
    for (int i = 0; i < kGroundCells; ++i)
    {
      // Counter-clockwise seen from +y: (x, z), (x, z+1), (x+1, z+1) and (x, z), (x+1, z+1),
      // (x+1, z).
      const vtkIdType p = j * n + i;
      const vtkIdType a[3] = { p, p + n, p + n + 1 }, b[3] = { p, p + n + 1, p + 1 };
      triangles->InsertNextCell(3, a);
      triangles->InsertNextCell(3, b);
    }
  }
  auto ground = vtkSmartPointer<vtkPolyData>::New();
  ground->SetPoints(points);
  ground->SetPolys(triangles);
  ground->GetPointData()->SetNormals(normals);
  return ground;
}

// How far from centre the scene reaches: the mesh's radius, or the ground's farthest corner.
double Reach(const double centre[3], double radius, vtkPolyData* ground)
{
  if (!ground)
  {
    return radius;
  }
  double b[6];
  ground->GetBounds(b);
  double reach = radius;
  for (int corner = 0; corner < 4; ++corner)
  {
    const double x = b[corner & 1] - centre[0], y = b[2] - centre[1],
                 z = b[4 + (corner >> 1)] - centre[2];
    reach = std::max(reach, std::sqrt(x * x + y * y + z * z));
  }
  return reach;
}

// Auto-fit: the bounding sphere fills the smaller field of view (as vtkRenderer::ResetCamera,
// computed here so the CPU path, which has no window, frames the same way); then --camera. The
// clipping range holds everything within reach of the centre (the ground's corners too).
void FitCamera(
  vtkCamera* camera, const double centre[3], double radius, double reach, const Options& o)
{
  camera->SetViewAngle(30.0);
  const double aspect = static_cast<double>(o.Width) / o.Height;
  double half = vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle());
  if (aspect < 1.0)
  {
    half = std::atan(std::tan(half) * aspect);
  }
  const double distance = radius / std::sin(half);
  camera->SetFocalPoint(centre[0], centre[1], centre[2]);
  camera->SetPosition(centre[0], centre[1], centre[2] + distance);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->Azimuth(o.Azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(o.Zoom);
  const double margin = std::max(1.5 * radius, 1.05 * reach);
  camera->SetClippingRange(std::max(distance - margin, 1e-3 * radius), distance + margin);
}

// Positional scene lights aimed at the centre.
void AddLights(vtkRenderer* renderer, const std::vector<Light>& lights, const double centre[3])
{
  for (const Light& l : lights)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(90.0);
    light->SetPosition(l.Position[0], l.Position[1], l.Position[2]);
    light->SetFocalPoint(centre[0], centre[1], centre[2]);
    light->SetColor(l.Color[0], l.Color[1], l.Color[2]);
    light->SetIntensity(l.Intensity);
    renderer->AddLight(light);
  }
}

} // namespace

vtkSmartPointer<vtkPolyData> ComputeNormals(
  vtkPolyData* surface, const Options& o, CapturingOutputWindow* log)
{
  vtkNew<vtkVertexNormals> normals;
  normals->SetInputData(surface);
  normals->SetWeighting(o.Weighting);
  ProgressPrinter progress{ "normals" };
  vtkNew<vtkCallbackCommand> progressCommand;
  progressCommand->SetCallback(ProgressPrinter::Callback);
  progressCommand->SetClientData(&progress);
  if (!o.Quiet && (o.Progress || surface->GetNumberOfPolys() >= 500000))
  {
    normals->AddObserver(vtkCommand::ProgressEvent, progressCommand);
  }
  UpdateOrFail(normals, log, "cannot compute the normals of '" + o.Input + "'");
  vtkSmartPointer<vtkPolyData> mesh = normals->GetOutput();
  if (mesh->GetNumberOfPolys() == 0 || !mesh->GetPointData()->GetNormals())
  {
    Fail("cannot compute the normals of '" + o.Input + "'");
  }
  return mesh;
}

Scene BuildScene(vtkPolyData* mesh, const Options& o)
{
  double centre[3], radius;
  BoundingSphere(mesh, o, centre, radius);

  Scene scene;
  scene.Mesh = mesh;
  scene.Renderer = vtkSmartPointer<vtkRenderer>::New();
  vtkRenderer* renderer = scene.Renderer;
  AddActor(renderer, mesh, o, 0.8);
  if (o.Ground)
  {
    double bounds[6];
    mesh->GetBounds(bounds);
    scene.Ground = MakeGround(bounds);
    AddActor(renderer, scene.Ground, o, 0.6);
  }
  renderer->SetAmbient(o.Ambient[0], o.Ambient[1], o.Ambient[2]);
  renderer->SetBackground(0.12, 0.12, 0.14);
  renderer->AutomaticLightCreationOff();

  vtkCamera* camera = renderer->GetActiveCamera();
  FitCamera(camera, centre, radius, Reach(centre, radius, scene.Ground), o);
  scene.Lights = o.Lights.empty() ? DefaultRig(camera, centre, radius) : o.Lights;
  AddLights(renderer, scene.Lights, centre);
  // Shadows and AO (both renderers) follow the VTK convention: vtkRenderer::UseShadows.
  renderer->SetUseShadows(o.Shadows);
  return scene;
}

} // namespace vtkshade
