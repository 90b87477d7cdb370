// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLightVisibility.h"

#include "vtkShadingFloat.h"
#include "vtkShadingRayService.h"
#include "vtkShadingSceneReader.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkShadingSettingChecks.h"
#include "vtkVertexNormals.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

// The filter runs in stages:
//   1. the lights (those switched on, intensity only) and the receivers' shading points: at the
//      points with their normals, or at the cell centroids with the face normals;
//   2. the ray service's scene: receivers and occluders as triangles, kept (with the shading
//      points) while the geometry and the association are unchanged;
//   3. the visibility of every shading point (shadow rays to each light, AO rays), in blocks of
//      256 points per vtkSMPTools task, and from it the arrays.

vtkStandardNewMacro(vtkLightVisibility);

using vtkShadingCore::ShadePoint;

namespace
{
bool Finite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A light of the filter: its output component, and where it is in the ray service's scene.
struct FilterLight
{
  bool On = false;
  int Slot = -1; // index in the scene's lights (and visibility values)
  double Intensity = 0.0;
};

// Stage 1: the shading points of the receivers.
struct ShadingPoints
{
  std::vector<ShadePoint> Points;
  std::vector<unsigned char> Valid; // a finite point with a usable normal
  vtkIdType Invalid = 0;
};

// The receivers' point normals: the active ones, or area-weighted vtkVertexNormals of their
// faces (points that are not finite, and the faces that use them, left out).
vtkSmartPointer<vtkDataArray> PointNormals(
  vtkPolyData* receivers, const std::vector<unsigned char>& finite)
{
  const vtkIdType n = receivers->GetNumberOfPoints();
  vtkDataArray* active = receivers->GetPointData()->GetNormals();
  if (active && active->GetNumberOfComponents() == 3 && active->GetNumberOfTuples() == n)
  {
    return active;
  }
  vtkNew<vtkPolyData> faces;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    receivers->GetPoint(i, p);
    points->SetPoint(i, finite[i] ? p[0] : 0.0, finite[i] ? p[1] : 0.0, finite[i] ? p[2] : 0.0);
  }
  faces->SetPoints(points);
  vtkNew<vtkIdList> ids;
  for (vtkCellArray* cells : { receivers->GetPolys(), receivers->GetStrips() })
  {
    vtkNew<vtkCellArray> kept;
    for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
    {
      cells->GetCellAtId(c, ids);
      bool ok = true;
      for (vtkIdType k = 0; k < ids->GetNumberOfIds() && ok; ++k)
      {
        const vtkIdType id = ids->GetId(k);
        ok = id >= 0 && id < n && finite[id];
      }
      if (ok)
      {
        kept->InsertNextCell(ids);
      }
    }
    cells == receivers->GetPolys() ? faces->SetPolys(kept) : faces->SetStrips(kept);
  }
  vtkNew<vtkVertexNormals> normals;
  normals->SetWeightingToArea();
  normals->SetInputData(faces);
  normals->Update();
  return normals->GetOutput()->GetPointData()->GetNormals();
}

// At the points, with their normals (one-sided).
ShadingPoints AtPoints(vtkPolyData* receivers, vtkShadingCore::ReferenceMesh& mesh)
{
  const vtkIdType n = receivers->GetNumberOfPoints();
  ShadingPoints sp;
  sp.Valid.assign(static_cast<size_t>(n), 0);
  std::vector<unsigned char> finite(static_cast<size_t>(n), 0);
  for (vtkIdType i = 0; i < n; ++i)
  {
    finite[i] = Finite(mesh.Points[i]) ? 1 : 0;
  }
  vtkSmartPointer<vtkDataArray> normals = PointNormals(receivers, finite);
  if (normals != receivers->GetPointData()->GetNormals())
  {
    // Computed normals: a point no face uses has none (vtkVertexNormals' fallback is not one).
    std::vector<unsigned char> used(static_cast<size_t>(n), 0);
    for (const glm::u32vec3& t : mesh.Triangles)
    {
      used[t.x] = used[t.y] = used[t.z] = 1;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      finite[i] = finite[i] && used[i];
    }
  }
  mesh.Normals.assign(static_cast<size_t>(n), glm::dvec3(0.0));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double v[3] = { 0.0, 0.0, 0.0 };
    if (normals)
    {
      normals->GetTuple(i, v);
    }
    const glm::dvec3 nv(v[0], v[1], v[2]);
    const double l2 = glm::dot(nv, nv);
    if (finite[i] && std::isfinite(l2) && l2 > 0.0)
    {
      mesh.Normals[i] = nv / std::sqrt(l2);
      sp.Valid[i] = 1;
    }
    else
    {
      ++sp.Invalid;
    }
  }
  sp.Points.resize(static_cast<size_t>(n));
  return sp;
}

// The centroid and unit face normal (sum of its triangles' area vectors) of a polygon or strip,
// with the error bound of the centroid (the corners as Embree stores them, re-centred float).
bool CellPoint(const vtkShadingCore::ReferenceMesh& mesh, vtkIdList* ids, bool strip,
  const glm::dvec3& center, ShadePoint& sp)
{
  const vtkIdType n = ids->GetNumberOfIds();
  const vtkIdType np = static_cast<vtkIdType>(mesh.Points.size());
  std::vector<glm::dvec3> corners, local;
  for (vtkIdType k = 0; k < n; ++k)
  {
    const vtkIdType id = ids->GetId(k);
    if (id < 0 || id >= np || !Finite(mesh.Points[id]))
    {
      return false;
    }
    corners.push_back(mesh.Points[id]);
    const glm::dvec3 d = mesh.Points[id] - center;
    local.emplace_back(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
  }
  if (n < 3)
  {
    return false;
  }
  glm::dvec3 area(0.0), sum(0.0);
  for (vtkIdType k = 0; k + 2 < n; ++k)
  {
    if (strip)
    {
      // Strip triangle k is (k, k+1, k+2), every other one reversed.
      const glm::dvec3 c = glm::cross(corners[k + 1] - corners[k], corners[k + 2] - corners[k]);
      area += (k & 1) ? -c : c;
    }
    else
    {
      // Fan triangle k is (0, k+1, k+2): the sum is Newell's normal of a planar polygon.
      area += glm::cross(corners[k + 1] - corners[0], corners[k + 2] - corners[0]);
    }
  }
  for (const glm::dvec3& c : corners)
  {
    sum += c;
  }
  const double l2 = glm::dot(area, area);
  if (!(l2 > 0.0) || !std::isfinite(l2))
  {
    return false;
  }
  const std::vector<double> weights(static_cast<size_t>(n), 1.0 / n);
  sp.P = sum / static_cast<double>(n);
  sp.N = sp.Ng = area / std::sqrt(l2);
  sp.Error =
    vtkShadingCore::InterpolationErrorBound(local.data(), weights.data(), static_cast<int>(n));
  return true;
}

// At the cell centroids (every cell of the output: vertices and lines get nothing).
ShadingPoints AtCells(vtkPolyData* receivers, const vtkShadingCore::RayService& rays)
{
  const vtkShadingCore::ReferenceMesh& mesh = rays.GetScene().Meshes[0];
  const vtkIdType first = receivers->GetNumberOfVerts() + receivers->GetNumberOfLines();
  const vtkIdType total = receivers->GetNumberOfCells();
  ShadingPoints sp;
  sp.Points.resize(static_cast<size_t>(total));
  sp.Valid.assign(static_cast<size_t>(total), 0);
  vtkNew<vtkIdList> ids;
  vtkIdType cellId = first;
  for (vtkCellArray* cells : { receivers->GetPolys(), receivers->GetStrips() })
  {
    const bool strip = cells == receivers->GetStrips();
    for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c, ++cellId)
    {
      cells->GetCellAtId(c, ids);
      ShadePoint& p = sp.Points[cellId];
      if (CellPoint(mesh, ids, strip, rays.GetCenter(), p))
      {
        p.Key = static_cast<uint64_t>(cellId) | (uint64_t(1) << 61);
        sp.Valid[cellId] = 1;
      }
      else
      {
        ++sp.Invalid;
      }
    }
  }
  return sp;
}

// A poly data's points and triangles (no normals: the ray service needs none for occluders).
vtkShadingCore::ReferenceMesh MeshOf(vtkPolyData* pd)
{
  vtkShadingCore::ReferenceMesh mesh;
  mesh.Points.resize(static_cast<size_t>(pd->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    mesh.Points[i] = glm::dvec3(p[0], p[1], p[2]);
  }
  mesh.Normals.assign(mesh.Points.size(), glm::dvec3(0.0));
  vtkShadingScene::Triangulate(pd, mesh.Triangles);
  return mesh;
}

// Stage 3: the output arrays.
struct Arrays
{
  vtkSmartPointer<vtkFloatArray> Visibility, Irradiance, AO;
};

// Visibility, irradiance and AO of points [i0, i1), `block` points per ComputeVisibility.
struct Evaluate
{
  const vtkShadingCore::RayService& Rays;
  const std::vector<FilterLight>& Lights;
  const ShadingPoints& Points;
  double MinimumDistance;
  bool AO;
  Arrays& Out;
  std::mutex Mutex;
  vtkShadingCore::RayCounts Counts;

  void operator()(vtkIdType i0, vtkIdType i1)
  {
    const int stride = this->Rays.GetVisibilityStride();
    std::vector<float> values(256 * static_cast<size_t>(std::max(stride, 1)));
    std::vector<float*> out(256);
    std::vector<ShadePoint> batch;
    std::vector<vtkIdType> ids;
    vtkShadingCore::RayCounts counts;
    for (vtkIdType b = i0; b < i1; b += 256)
    {
      batch.clear();
      ids.clear();
      for (vtkIdType i = b; i < std::min(i1, b + 256); ++i)
      {
        if (this->Points.Valid[i])
        {
          out[batch.size()] = values.data() + batch.size() * stride;
          batch.push_back(this->Points.Points[i]);
          ids.push_back(i);
        }
        else
        {
          this->Write(i, nullptr, nullptr);
        }
      }
      this->Rays.ComputeVisibility(batch.data(), out.data(), batch.size(), counts);
      for (size_t k = 0; k < batch.size(); ++k)
      {
        this->Write(ids[k], &batch[k], out[k]);
      }
    }
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Counts += counts;
  }

  // One point's values (sp null: an invalid point, all 0).
  void Write(vtkIdType i, const ShadePoint* sp, const float* vis)
  {
    const std::vector<vtkShadingCore::BlinnPhongLight>& lights = this->Rays.GetScene().Lights;
    double irradiance = 0.0;
    for (size_t k = 0; k < this->Lights.size(); ++k)
    {
      float v = 0.0f;
      const FilterLight& fl = this->Lights[k];
      glm::dvec3 l;
      double atten = 0.0;
      if (sp && fl.On &&
        vtkShadingCore::LightGeometry(lights[fl.Slot], sp->P, this->MinimumDistance, l, atten))
      {
        const double cosine = glm::dot(sp->N, l);
        if (cosine > 0.0 && atten > 0.0)
        {
          v = vis[fl.Slot];
          irradiance += fl.Intensity * cosine * atten * v;
        }
      }
      this->Out.Visibility->SetTypedComponent(i, static_cast<int>(k), v);
    }
    // Saturated at the largest float rather than overflowing the float array to infinity.
    this->Out.Irradiance->SetValue(
      i, static_cast<float>(std::min<double>(irradiance, std::numeric_limits<float>::max())));
    if (this->AO)
    {
      this->Out.AO->SetValue(i, sp ? vis[this->Rays.GetVisibilityStride() - 1] : 0.0f);
    }
  }
};

vtkSmartPointer<vtkFloatArray> NewArray(const char* name, int components, vtkIdType tuples)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}
}

// What the filter keeps between executions: its lights, and the ray service's scene with the
// shading points, valid while the geometry it was built from is unchanged.
struct vtkLightVisibility::Internals
{
  vtkNew<vtkLightCollection> Lights;
  struct Geometry
  {
    vtkPolyData* Receivers = nullptr;
    vtkMTimeType ReceiversTime = 0;
    vtkPolyData* Occluders = nullptr;
    vtkMTimeType OccludersTime = 0;
    vtkPolyData* Additional = nullptr;
    vtkMTimeType AdditionalTime = 0;
    int Association = -1;
    bool operator==(const Geometry& o) const
    {
      return this->Receivers == o.Receivers && this->ReceiversTime == o.ReceiversTime &&
        this->Occluders == o.Occluders && this->OccludersTime == o.OccludersTime &&
        this->Additional == o.Additional && this->AdditionalTime == o.AdditionalTime &&
        this->Association == o.Association;
    }
  };
  Geometry Built;
  std::unique_ptr<vtkShadingCore::RayService> Rays;
  ShadingPoints Points;
  vtkIdType BVHBuilds = 0;

  std::vector<FilterLight> ReadLights(std::vector<vtkShadingCore::BlinnPhongLight>& sceneLights);
  bool UpdateGeometry(vtkPolyData* receivers, vtkPolyData* occluders, vtkPolyData* additional,
    int association, const vtkShadingCore::ReferenceScene& lighting, vtkObject* owner);
};

//------------------------------------------------------------------------------
vtkLightVisibility::vtkLightVisibility()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkLightVisibility::~vtkLightVisibility() = default;

//------------------------------------------------------------------------------
void vtkLightVisibility::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Association: " << (this->Association == POINTS ? "Points" : "Cells") << "\n";
  os << indent << "Lights: " << this->Internal->Lights->GetNumberOfItems() << "\n";
  os << indent << "AmbientOcclusionSamples: " << this->AmbientOcclusionSamples << "\n";
  os << indent << "AmbientOcclusionDistance: " << this->AmbientOcclusionDistance << "\n";
  os << indent << "MinimumDistance: " << this->MinimumDistance << "\n";
  os << indent << "NumberOfRaysLastExecute: " << this->NumberOfRaysLastExecute << "\n";
  os << indent << "NumberOfInvalidPointsLastExecute: " << this->NumberOfInvalidPointsLastExecute
     << "\n";
}

//------------------------------------------------------------------------------
void vtkLightVisibility::AddLight(vtkLight* light)
{
  if (light)
  {
    this->Internal->Lights->AddItem(light);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkLightVisibility::RemoveAllLights()
{
  if (this->Internal->Lights->GetNumberOfItems() > 0)
  {
    this->Internal->Lights->RemoveAllItems();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkLightCollection* vtkLightVisibility::GetLights()
{
  return this->Internal->Lights;
}

//------------------------------------------------------------------------------
void vtkLightVisibility::SetAmbientOcclusionSamples(int n)
{
  vtkShadingSettings::Set(this, vtkShadingSettings::ValidCount(this, "AmbientOcclusionSamples", n),
    this->AmbientOcclusionSamples, n);
}

//------------------------------------------------------------------------------
void vtkLightVisibility::SetAmbientOcclusionDistance(double d)
{
  vtkShadingSettings::Set(this,
    vtkShadingSettings::ValidFinite(this, "AmbientOcclusionDistance", d),
    this->AmbientOcclusionDistance, d);
}

//------------------------------------------------------------------------------
void vtkLightVisibility::SetMinimumDistance(double d)
{
  vtkShadingSettings::Set(
    this, vtkShadingSettings::ValidPositive(this, "MinimumDistance", d), this->MinimumDistance, d);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkLightVisibility::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  vtkCollectionSimpleIterator it;
  this->Internal->Lights->InitTraversal(it);
  while (vtkLight* light = this->Internal->Lights->GetNextLight(it))
  {
    t = std::max(t, light->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkLightVisibility::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
// Stage 1: the lights that are on (intensity only, full shadows), one component each.
std::vector<FilterLight> vtkLightVisibility::Internals::ReadLights(
  std::vector<vtkShadingCore::BlinnPhongLight>& sceneLights)
{
  std::vector<FilterLight> lights;
  vtkCollectionSimpleIterator it;
  this->Lights->InitTraversal(it);
  while (vtkLight* light = this->Lights->GetNextLight(it))
  {
    FilterLight fl;
    // A non-finite intensity is off (RequestData reports it).
    fl.On =
      light->GetSwitch() && light->GetIntensity() > 0.0 && std::isfinite(light->GetIntensity());
    if (fl.On)
    {
      const double* p = light->GetTransformedPosition();
      const double* f = light->GetTransformedFocalPoint();
      vtkShadingCore::BlinnPhongLight l =
        vtkShadingScene::LightAt(light, glm::dvec3(p[0], p[1], p[2]), glm::dvec3(f[0], f[1], f[2]),
          vtkShadingCore::Falloff::InverseSquare)
          .Light;
      l.ShadowAttenuation = 1.0; // a blocked ray blocks all of the light
      fl.Slot = static_cast<int>(sceneLights.size());
      fl.Intensity = light->GetIntensity();
      sceneLights.push_back(l);
    }
    lights.push_back(fl);
  }
  return lights;
}

//------------------------------------------------------------------------------
// Stage 2: the ray service's scene (receivers first, then the occluders) and the shading points;
// kept while the receivers, the occluders and the association are unchanged.
bool vtkLightVisibility::Internals::UpdateGeometry(vtkPolyData* receivers, vtkPolyData* occluders,
  vtkPolyData* additional, int association, const vtkShadingCore::ReferenceScene& lighting,
  vtkObject* owner)
{
  const Geometry key{ receivers, receivers->GetMTime(), occluders,
    occluders ? occluders->GetMTime() : 0, additional, additional ? additional->GetMTime() : 0,
    association };
  if (this->Rays && key == this->Built)
  {
    this->Rays->SetLighting(lighting);
    return true;
  }
  this->Rays.reset();
  vtkShadingCore::ReferenceScene scene = lighting;
  vtkShadingCore::ReferenceMesh receiverMesh = MeshOf(receivers);
  if (association == POINTS)
  {
    this->Points = AtPoints(receivers, receiverMesh);
  }
  scene.Meshes.push_back(std::move(receiverMesh));
  for (vtkPolyData* o : { occluders, additional })
  {
    if (o && o->GetNumberOfPoints() > 0)
    {
      scene.Meshes.push_back(MeshOf(o));
    }
  }
  auto rays = std::make_unique<vtkShadingCore::RayService>();
  rays->SetErrorHandler(
    [owner](const std::string& message) { vtkErrorWithObjectMacro(owner, << message); });
  if (!rays->SetScene(scene))
  {
    vtkErrorWithObjectMacro(owner, "The ray-traced scene could not be built.");
    return false;
  }
  if (association == POINTS)
  {
    for (size_t i = 0; i < this->Points.Points.size(); ++i)
    {
      this->Points.Points[i] =
        rays->VertexShadePoint(0, static_cast<uint32_t>(i), false, glm::dvec3(0.0));
    }
  }
  else
  {
    this->Points = AtCells(receivers, *rays);
  }
  this->Rays = std::move(rays);
  this->Built = key;
  ++this->BVHBuilds;
  return true;
}

//------------------------------------------------------------------------------
int vtkLightVisibility::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* receivers = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* occluders = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfRaysLastExecute = 0;
  this->NumberOfInvalidPointsLastExecute = 0;
  if (!receivers || !output)
  {
    return 0;
  }
  for (vtkPolyData* in : { receivers, occluders, this->AdditionalOccluders.Get() })
  {
    const std::string problem = in ? vtkShadingScene::CellsProblem(in) : std::string();
    if (!problem.empty())
    {
      vtkErrorMacro(<< "The " << (in == receivers ? "receivers" : "occluders") << ": " << problem
                    << "; the output is empty.");
      output->Initialize();
      return 1;
    }
  }
  output->ShallowCopy(receivers);
  if (receivers->GetNumberOfPoints() == 0 || receivers->GetNumberOfCells() == 0)
  {
    return 1; // empty in, empty out
  }
  if (receivers->GetNumberOfPolys() + receivers->GetNumberOfStrips() == 0)
  {
    vtkErrorMacro("The receivers have no polygons or strips: nothing to evaluate.");
    return 1;
  }
  Internals& in = *this->Internal;
  vtkCollectionSimpleIterator lit;
  in.Lights->InitTraversal(lit);
  while (vtkLight* light = in.Lights->GetNextLight(lit))
  {
    if (!std::isfinite(light->GetIntensity()))
    {
      vtkErrorMacro(<< "A light's intensity is " << light->GetIntensity()
                    << ": it is ignored (its component is 0).");
    }
  }
  vtkShadingCore::ReferenceScene lighting;
  const std::vector<FilterLight> lights = in.ReadLights(lighting.Lights);
  if (lights.empty() && this->AmbientOcclusionSamples == 0)
  {
    vtkErrorMacro("No lights and no ambient occlusion: nothing to compute (AddLight or"
                  " SetAmbientOcclusionSamples).");
    return 1;
  }
  lighting.Shadows = !lighting.Lights.empty();
  lighting.Terms.Ambient = this->AmbientOcclusionSamples > 0;
  lighting.AOSamples = this->AmbientOcclusionSamples;
  lighting.AODistance = this->AmbientOcclusionDistance;
  lighting.MinDistance = this->MinimumDistance;
  this->UpdateProgress(0.05);
  if (!in.UpdateGeometry(
        receivers, occluders, this->AdditionalOccluders, this->Association, lighting, this))
  {
    return 1;
  }
  this->NumberOfBVHBuilds = in.BVHBuilds;
  this->UpdateProgress(0.2);

  // Stage 3: the visibility of every shading point, and the arrays.
  const vtkIdType n = static_cast<vtkIdType>(in.Points.Points.size());
  Arrays out;
  out.Visibility =
    NewArray("LightVisibility", std::max<int>(1, static_cast<int>(lights.size())), n);
  out.Irradiance = NewArray("Irradiance", 1, n);
  if (this->AmbientOcclusionSamples > 0)
  {
    out.AO = NewArray("AmbientOcclusion", 1, n);
  }
  Evaluate evaluate{ *in.Rays, lights, in.Points, this->MinimumDistance,
    this->AmbientOcclusionSamples > 0, out, {}, {} };
  vtkSMPTools::For(0, n, 1024, evaluate);
  this->NumberOfRaysLastExecute = evaluate.Counts.Total();
  this->NumberOfInvalidPointsLastExecute = in.Points.Invalid;

  vtkDataSetAttributes* attributes = this->Association == POINTS
    ? static_cast<vtkDataSetAttributes*>(output->GetPointData())
    : static_cast<vtkDataSetAttributes*>(output->GetCellData());
  if (!lights.empty())
  {
    attributes->AddArray(out.Visibility);
    attributes->AddArray(out.Irradiance);
  }
  if (out.AO)
  {
    attributes->AddArray(out.AO);
  }
  this->UpdateProgress(1.0);
  return 1;
}
