// SPDX-License-Identifier: BSD-3-Clause
// The ray service's shading points at each frequency, and hits rebuilt on a known triangle (see
// vtkShadingRayService.h).
#include "vtkShadingRayService.h"
#include "vtkShadingRayServiceInternals.h"

#include "vtkShadingFloat.h"
#include "vtkShadingSampling.h"

#include <algorithm>
#include <cmath>

namespace vtkShadingCore
{

glm::dvec3 FaceNormal(const ReferenceMesh& m, const glm::u32vec3& t)
{
  const glm::dvec3 c = glm::cross(m.Points[t.y] - m.Points[t.x], m.Points[t.z] - m.Points[t.x]);
  const double l2 = glm::dot(c, c);
  return l2 > 0.0 ? c / std::sqrt(l2) : glm::dvec3(0.0, 0.0, 1.0);
}

namespace
{
// The float (re-centred) vertices of a triangle, as Embree stores them.
void LocalCorners(
  const ReferenceMesh& m, const glm::u32vec3& tri, const glm::dvec3& center, glm::dvec3 q[3])
{
  const unsigned ids[3] = { tri.x, tri.y, tri.z };
  for (int k = 0; k < 3; ++k)
  {
    const glm::dvec3 d = m.Points[ids[k]] - center;
    q[k] = glm::dvec3(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
  }
}
}

ShadePoint RayService::FaceShadePoint(int32_t global, const glm::dvec3& eye) const
{
  const Internals& in = *this->Internal;
  const int32_t meshIndex = in.TriMesh[global];
  const ReferenceMesh& m = in.Data.Meshes[meshIndex];
  const glm::u32vec3 tri = m.Triangles[in.TriLocal[global]];
  glm::dvec3 q[3];
  LocalCorners(m, tri, in.Center, q);
  const glm::dvec3 fn = FaceNormal(m, tri);
  const double third[3] = { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 };
  ShadePoint sp;
  sp.Mesh = meshIndex;
  sp.P = (m.Points[tri.x] + m.Points[tri.y] + m.Points[tri.z]) / 3.0;
  sp.Ng = fn;
  sp.N = TowardEye(fn, fn, sp.P, eye);
  sp.Error = InterpolationErrorBound(q, third);
  sp.Key = PositionKey(sp.P, 1); // by position: the same for any numbering of the meshes
  sp.Triangle = global;
  sp.Cell = ShadowCulling::Cell(third);
  return sp;
}

RayService::Internals::Facing RayService::Internals::FacingOf(int32_t global) const
{
  const ReferenceMesh& m = this->Data.Meshes[this->TriMesh[global]];
  const glm::u32vec3 tri = m.Triangles[this->TriLocal[global]];
  return { FaceNormal(m, tri), (m.Points[tri.x] + m.Points[tri.y] + m.Points[tri.z]) / 3.0 };
}

bool RayService::FacesAway(int32_t global, const glm::dvec3& eye) const
{
  const Internals& in = *this->Internal;
  const Internals::Facing f = in.Facings.empty() ? in.FacingOf(global) : in.Facings[global];
  return glm::dot(f.N, eye - f.P) < 0.0; // TowardEye's test
}

void RayService::PrepareFacing()
{
  Internals& in = *this->Internal;
  if (!in.Facings.empty() || in.TriMesh.empty())
  {
    return;
  }
  in.Facings.resize(in.TriMesh.size());
  for (size_t g = 0; g < in.TriMesh.size(); ++g)
  {
    in.Facings[g] = in.FacingOf(static_cast<int32_t>(g));
  }
}

ShadePoint RayService::VertexShadePoint(
  int32_t mesh, uint32_t vertex, bool back, const glm::dvec3& fallback) const
{
  const Internals& in = *this->Internal;
  const ReferenceMesh& m = in.Data.Meshes[mesh];
  const glm::dvec3 d = m.Points[vertex] - in.Center;
  const glm::dvec3 q(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z));
  const double one[3] = { 1.0, 0.0, 0.0 };
  const glm::dvec3 qv[3] = { q, q, q };
  ShadePoint sp;
  sp.Mesh = mesh;
  sp.P = m.Points[vertex];
  const glm::dvec3 nv = SafeNormalize(m.Normals[vertex], fallback);
  sp.N = back ? -nv : nv;
  sp.Ng = sp.N; // a vertex has no face: offset along its normal
  sp.Error = InterpolationErrorBound(qv, one);
  sp.Key = PositionKey(sp.P, back ? 3 : 2); // by position: the same for any numbering
  return sp;
}

void RayService::Internals::FragmentPoint(
  const PrimaryHit& hit, const glm::dvec3& eye, glm::dvec3& p, glm::dvec3& n, glm::dvec3& fn) const
{
  const ReferenceMesh& m = this->Data.Meshes[hit.Mesh];
  const glm::u32vec3 tri = m.Triangles[hit.Triangle];
  const double* b = hit.B;
  const int32_t global = this->TriFirst[hit.Mesh] + static_cast<int32_t>(hit.Triangle);
  fn = this->Facings.empty() ? FaceNormal(m, tri) : this->Facings[global].N;
  p = b[0] * m.Points[tri.x] + b[1] * m.Points[tri.y] + b[2] * m.Points[tri.z];
  const glm::dvec3 ni = b[0] * m.Normals[tri.x] + b[1] * m.Normals[tri.y] + b[2] * m.Normals[tri.z];
  n = TowardEye(SafeNormalize(ni, fn), fn, p, eye);
}

ShadePoint RayService::FragmentShadePoint(
  const PrimaryHit& hit, const glm::dvec3& eye, uint64_t key) const
{
  const Internals& in = *this->Internal;
  const ReferenceMesh& m = in.Data.Meshes[hit.Mesh];
  const glm::u32vec3 tri = m.Triangles[hit.Triangle];
  glm::dvec3 q[3];
  LocalCorners(m, tri, in.Center, q);
  const int32_t global = in.TriFirst[hit.Mesh] + static_cast<int32_t>(hit.Triangle);
  ShadePoint sp;
  sp.Mesh = hit.Mesh;
  in.FragmentPoint(hit, eye, sp.P, sp.N, sp.Ng);
  const double* b = hit.B;
  sp.Error = InterpolationErrorBound(q, b);
  sp.Key = key;
  sp.Triangle = global;
  sp.Cell = ShadowCulling::Cell(b);
  return sp;
}

PrimaryHit RayService::HitOnTriangle(
  int32_t global, const glm::dvec3& origin, const glm::dvec3& direction) const
{
  const Internals& in = *this->Internal;
  PrimaryHit hit;
  if (global < 0 || static_cast<size_t>(global) >= in.TriMesh.size() ||
    !std::isfinite(glm::dot(origin, origin)) || !std::isfinite(glm::dot(direction, direction)))
  {
    return hit;
  }
  const ReferenceMesh& m = in.Data.Meshes[in.TriMesh[global]];
  const glm::u32vec3 tri = m.Triangles[in.TriLocal[global]];
  // Moeller-Trumbore in double, relative to the first corner.
  const glm::dvec3 q0 = m.Points[tri.x] - in.Center;
  const glm::dvec3 e1 = m.Points[tri.y] - in.Center - q0;
  const glm::dvec3 e2 = m.Points[tri.z] - in.Center - q0;
  const glm::dvec3 p = glm::cross(direction, e2);
  const double det = glm::dot(e1, p);
  double u = 1.0 / 3.0, v = 1.0 / 3.0;
  if (det != 0.0 && std::isfinite(det))
  {
    const glm::dvec3 s = origin - in.Center - q0;
    u = glm::dot(s, p) / det;
    v = glm::dot(direction, glm::cross(s, e1)) / det;
    if (!std::isfinite(u) || !std::isfinite(v))
    {
      u = v = 1.0 / 3.0;
    }
  }
  const double b[3] = { std::max(0.0, 1.0 - u - v), std::max(0.0, u), std::max(0.0, v) };
  const double sum = b[0] + b[1] + b[2];
  hit.Mesh = in.TriMesh[global];
  hit.Triangle = static_cast<uint32_t>(in.TriLocal[global]);
  for (int k = 0; k < 3; ++k)
  {
    hit.B[k] = b[k] / sum; // sum >= 1: the clamping only raised coordinates
  }
  return hit;
}

} // namespace vtkShadingCore
