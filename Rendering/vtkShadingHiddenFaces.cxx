// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingHiddenFaces.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace vtkShadingCore
{

bool HiddenFaces::Build(
  const std::vector<glm::dvec3>& points, const std::vector<glm::u32vec3>& triangles)
{
  this->Planes.clear();
  this->Ball = ShadowCulling::Ball();
  if (!ShadowCulling::InnerBall(points, triangles, this->Ball, &this->Same) ||
    this->Ball.Outward == 0)
  {
    this->Ball.Outward = 0;
    std::vector<uint32_t>().swap(this->Same);
    return false;
  }
  // (InnerBall accepted: every index is in range and every corner finite.)
  this->Centre = 0.5 * (this->Ball.Lo + this->Ball.Hi);
  double r2 = 0.0;
  this->Planes.resize(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    const glm::dvec3 a = points[triangles[t].x] - this->Centre;
    const glm::dvec3 b = points[triangles[t].y] - this->Centre;
    const glm::dvec3 c = points[triangles[t].z] - this->Centre;
    r2 = std::max({ r2, glm::dot(a, a), glm::dot(b, b), glm::dot(c, c) });
    glm::dvec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    // A triangle without a normal is never skipped (a zero plane hides nothing).
    n = len > 0.0 ? n / len : glm::dvec3(0.0);
    this->Planes[t] = glm::vec4(glm::vec3(n), static_cast<float>(glm::dot(n, (a + b + c) / 3.0)));
  }
  this->Radius = std::sqrt(r2);
  return true;
}

size_t HiddenFaces::Select(const glm::dvec3& eye, int side, const std::vector<uint32_t>& indices,
  std::vector<uint32_t>& visible, bool keepIds)
{
  visible.clear();
  const size_t n = this->Planes.size();
  if (side == 0 || n == 0 || 3 * n != indices.size())
  {
    visible.assign(indices.begin(), indices.end());
    return 0;
  }
  // Conservative: |eye - p| <= |eye - Centre| + Radius for any point p of a triangle, and the
  // float rounding of the planes and the dot product stays below 1e-6 of that bound.
  const glm::dvec3 rel = eye - this->Centre;
  const glm::vec3 e(rel);
  const float bound = static_cast<float>((Margin + 1e-6) * (glm::length(rel) + this->Radius));
  const float s = static_cast<float>(side);
  this->Away.resize(n);
  this->NearFront.assign(this->Same.size(), 0);
  for (size_t t = 0; t < n; ++t)
  {
    const glm::vec4& q = this->Planes[t];
    const float h = s * (q.x * e.x + q.y * e.y + q.z * e.z - q.w);
    this->Away[t] = h < -bound ? 1 : 0;
  }
  // No triangle around a corner of one that does not face away is skipped (there the back
  // faces meet the front ones at the silhouette, with depths that rounding may order either way).
  for (size_t t = 0; t < n; ++t)
  {
    if (!this->Away[t])
    {
      for (int k = 0; k < 3; ++k)
      {
        this->NearFront[this->Same[indices[3 * t + k]]] = 1;
      }
    }
  }
  visible.resize(3 * n);
  size_t kept = 0, skipped = 0;
  for (size_t t = 0; t < n; ++t)
  {
    const uint32_t a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
    const bool skip = this->Away[t] &&
      !(this->NearFront[this->Same[a]] | this->NearFront[this->Same[b]] |
        this->NearFront[this->Same[c]]);
    visible[kept] = a;
    visible[kept + 1] = skip && keepIds ? a : b;
    visible[kept + 2] = skip && keepIds ? a : c;
    kept += skip && !keepIds ? 0 : 3; // written always, kept only when it may be seen
    skipped += skip ? 1 : 0;
  }
  visible.resize(kept);
  return skipped;
}

} // namespace vtkShadingCore
