// SPDX-License-Identifier: BSD-3-Clause
// RayService's shadow culling (see vtkShadingRayService.h and vtkShadingShadowCulling.h).
#include "vtkShadingHiddenFaces.h"
#include "vtkShadingRayService.h"
#include "vtkShadingRayServiceInternals.h"

#include <algorithm>
#include <cmath>

namespace vtkShadingCore
{

// What the classification depends on: per light, whether it casts shadows, whether it is
// positional, and its position or direction. Empty without shadows.
std::vector<double> RayService::Internals::ShadowCullingKey() const
{
  std::vector<double> key;
  if (!this->Data.Shadows)
  {
    return key;
  }
  for (const BlinnPhongLight& light : this->Data.Lights)
  {
    const glm::dvec3& p = light.Positional ? light.Position : light.ToLight;
    key.insert(key.end(),
      { light.ShadowAttenuation > 0.0 ? 1.0 : 0.0, light.Positional ? 1.0 : 0.0, p.x, p.y, p.z });
  }
  return key;
}

bool RayService::IsShadowCullingStale() const
{
  // SetScene and a SetLighting that changes the key forget the classification: it is stale
  // exactly when there is none (no key computed per frame).
  const Internals& in = *this->Internal;
  return in.Scene && in.Data.Shadows && !in.Data.Lights.empty() && in.CullingKey.empty();
}

bool RayService::PrepareShadowCulling()
{
  Internals& in = *this->Internal;
  if (!this->IsShadowCullingStale())
  {
    return false;
  }
  if (!in.CullerBuilt)
  {
    // The corners as Embree holds them (AddMesh).
    std::vector<glm::dvec3> corners;
    corners.reserve(3 * in.TriMesh.size());
    for (size_t t = 0; t < in.TriMesh.size(); ++t)
    {
      const ReferenceMesh& m = in.Data.Meshes[in.TriMesh[t]];
      const glm::u32vec3 tri = m.Triangles[in.TriLocal[t]];
      for (uint32_t v : { tri.x, tri.y, tri.z })
      {
        corners.push_back(glm::dvec3(in.EmbreeVertex(m.Points[v])));
      }
    }
    in.Culler.Build(corners);
    in.Culler.SetBalls(in.InnerBalls());
    in.CullerBuilt = true;
  }
  in.CullingKey = in.ShadowCullingKey();
  in.Unblocked.assign(in.TriMesh.size() * in.Data.Lights.size(), 0);
  in.ShadowFree.assign(in.TriMesh.size(), 0);
  in.Umbra.assign(in.Culler.HasBalls() ? in.Unblocked.size() : 0, 0);
  ++in.Cullings;
  return true;
}

void RayService::Internals::BuildMeshBalls()
{
  if (this->MeshBallsBuilt)
  {
    return;
  }
  this->MeshBalls.assign(this->Data.Meshes.size(), ShadowCulling::Ball());
  for (size_t k = 0; k < this->Data.Meshes.size(); ++k)
  {
    const ReferenceMesh& m = this->Data.Meshes[k];
    std::vector<glm::dvec3> points(m.Points.size());
    std::transform(m.Points.begin(), m.Points.end(), points.begin(),
      [this](const glm::dvec3& p) { return glm::dvec3(this->EmbreeVertex(p)); });
    if (!ShadowCulling::InnerBall(points, m.Triangles, this->MeshBalls[k]))
    {
      this->MeshBalls[k] = ShadowCulling::Ball();
    }
  }
  this->MeshBallsBuilt = true;
}

// The balls of the opaque meshes (a translucent mesh transmits: it proves no umbra).
std::vector<ShadowCulling::Ball> RayService::Internals::InnerBalls()
{
  this->BuildMeshBalls();
  std::vector<ShadowCulling::Ball> balls;
  for (size_t k = 0; k < this->MeshBalls.size(); ++k)
  {
    if (this->MeshBalls[k].R > 0.0 && k < this->Opacity.size() && this->Opacity[k] >= 1.0f)
    {
      balls.push_back(this->MeshBalls[k]);
    }
  }
  return balls;
}

void RayService::PrepareBackFaces()
{
  if (this->Internal->Scene)
  {
    this->Internal->BuildMeshBalls();
  }
}

int RayService::BackFaceSide(int32_t mesh, const glm::dvec3& eye) const
{
  const Internals& in = *this->Internal;
  if (mesh < 0 || static_cast<size_t>(mesh) >= in.MeshBalls.size() ||
    in.Facings.size() != in.TriMesh.size())
  {
    return 0;
  }
  return HiddenFaces::Side(in.MeshBalls[mesh], eye - in.Center);
}

bool RayService::HiddenFromEye(int32_t global, const glm::dvec3& eye, int side) const
{
  const Internals& in = *this->Internal;
  if (global < 0 || static_cast<size_t>(global) >= in.Facings.size())
  {
    return false;
  }
  const Internals::Facing& f = in.Facings[global];
  return HiddenFaces::FacesAway(f.N, f.P, eye, side);
}

void RayService::CullShadows(int32_t begin, int32_t end) const
{
  Internals& in = *this->Internal; // (its tables: each call writes its own range)
  const std::vector<BlinnPhongLight>& lights = in.Data.Lights;
  const size_t nl = lights.size();
  if (nl == 0 || in.ShadowFree.empty() || begin < 0 ||
    static_cast<size_t>(end) > in.ShadowFree.size())
  {
    return;
  }
  // From any point of the scene, a directional light's rays leave its box within a diagonal.
  const double reach = 2.0 * in.Diagonal;
  for (int32_t t = begin; t < end; ++t)
  {
    uint32_t all = ShadowCulling::AllCells;
    for (size_t li = 0; li < nl; ++li)
    {
      const BlinnPhongLight& light = lights[li];
      if (!(light.ShadowAttenuation > 0.0))
      {
        continue; // casts no shadow ray
      }
      const double len = glm::length(light.ToLight);
      const uint32_t cells = light.Positional
        ? in.Culler.Classify(t, light.Position - in.Center, true, 0.0)
        : (len > 0.0 ? in.Culler.Classify(t, light.ToLight / len, false, reach) : 0u);
      in.Unblocked[static_cast<size_t>(t) * nl + li] = cells;
      all &= cells;
      if (!in.Umbra.empty() && cells != ShadowCulling::AllCells)
      {
        const uint32_t blocked = light.Positional
          ? in.Culler.ClassifyBlocked(t, light.Position - in.Center, true)
          : (len > 0.0 ? in.Culler.ClassifyBlocked(t, light.ToLight / len, false) : 0u);
        in.Umbra[static_cast<size_t>(t) * nl + li] = blocked & ~cells;
      }
    }
    in.ShadowFree[t] = all;
  }
}

void RayService::CullAllShadows()
{
  if (this->PrepareShadowCulling())
  {
    this->CullShadows(0, this->GetNumberOfTriangles());
  }
}

void RayService::ReleaseShadowCulling()
{
  Internals& in = *this->Internal;
  in.ForgetShadowCulling();
  in.Culler = ShadowCulling();
}

bool RayService::IsShadowFree(int32_t global) const
{
  const Internals& in = *this->Internal;
  return global >= 0 && static_cast<size_t>(global) < in.ShadowFree.size() &&
    in.ShadowFree[global] == ShadowCulling::AllCells;
}

bool RayService::DecidedShadows(
  const PrimaryHit& hit, const glm::dvec3& eye, float* out, RayCounts& counts) const
{
  const Internals& in = *this->Internal;
  const ReferenceScene& sc = in.Data;
  const size_t nl = sc.Lights.size();
  if (!sc.Shadows || nl == 0 || (sc.AOSamples > 0 && sc.Terms.Ambient) || hit.Mesh < 0 ||
    static_cast<size_t>(hit.Mesh) >= sc.Meshes.size())
  {
    return false;
  }
  const size_t global = static_cast<size_t>(in.TriFirst[hit.Mesh]) + hit.Triangle;
  if (global >= in.ShadowFree.size() || in.Unblocked.size() != in.ShadowFree.size() * nl)
  {
    return false;
  }
  const int cell = ShadowCulling::Cell(hit.B);
  const uint32_t* unblocked = in.Unblocked.data() + global * nl;
  const uint32_t* umbra = in.Umbra.empty() ? nullptr : in.Umbra.data() + global * nl;
  for (size_t li = 0; li < nl; ++li)
  {
    if (sc.Lights[li].ShadowAttenuation > 0.0 && !CellCovered(unblocked, li, cell) &&
      !CellCovered(umbra, li, cell))
    {
      return false; // a ray to cast
    }
  }
  glm::dvec3 p, n, fn;
  in.FragmentPoint(hit, eye, p, n, fn);
  const glm::dvec3 local = p - in.Center;
  // EmitOcclusionRays's range check of the ray origins, in bounds: a classified triangle's
  // corners are within Embree's range (1e18), so its points' error bounds and offsets are below
  // 1e13; an origin within 1e17 of the centre stays in range.
  if (!(std::max({ std::fabs(local.x), std::fabs(local.y), std::fabs(local.z) }) <= 1e17))
  {
    return false;
  }
  RayCounts c;
  for (size_t li = 0; li < nl; ++li)
  {
    const BlinnPhongLight& light = sc.Lights[li];
    out[li] = 1.0f;
    glm::dvec3 l;
    double tfar;
    if (!NeedsShadowRay(light, p, n, sc.MinDistance, l, tfar))
    {
      continue; // (EmitOcclusionRays's tests, in its order)
    }
    if (CellCovered(unblocked, li, cell))
    {
      ++c.Culled;
      continue;
    }
    if (!IsInEmbreeRange(l) || !IsValidRayExtent(RayExtent(tfar)))
    {
      ++c.Skipped;
      continue;
    }
    ++c.Culled;
    ++c.Umbra;
    out[li] = ShadowValue(BlockedFactor(light), 0.0f);
  }
  counts += c;
  return true;
}

const uint32_t* RayService::GetShadowFreeCells() const
{
  const Internals& in = *this->Internal;
  return in.ShadowFree.size() == in.TriMesh.size() && !in.ShadowFree.empty() ? in.ShadowFree.data()
                                                                             : nullptr;
}

int RayService::GetNumberOfShadowCullings() const
{
  return this->Internal->Cullings;
}

size_t RayService::GetShadowCullingMemory() const
{
  const Internals& in = *this->Internal;
  return in.Culler.GetMemory() +
    (in.Unblocked.capacity() + in.ShadowFree.capacity() + in.Umbra.capacity()) * 4 +
    in.CullingKey.capacity() * sizeof(double);
}

} // namespace vtkShadingCore
