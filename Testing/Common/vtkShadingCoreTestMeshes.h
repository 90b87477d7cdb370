// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingCoreTestMeshes.h
 * @brief  Meshes for the tests of the VTK-free core (no VTK here: the core tests link the core
 *         alone).
 */
#ifndef vtkShadingCoreTestMeshes_h
#define vtkShadingCoreTestMeshes_h

#include "vtkShadingRayService.h"

#include <cmath>

namespace vtkShadingCoreTest
{

/// An n x n grid of 2 n^2 triangles: corner o, edge vectors u and v, unit normal u x v.
inline vtkShadingCore::ReferenceMesh Grid(
  const glm::dvec3& o, const glm::dvec3& u, const glm::dvec3& v, int n)
{
  vtkShadingCore::ReferenceMesh m;
  const glm::dvec3 nrm = glm::normalize(glm::cross(u, v));
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      m.Points.push_back(o + (double(i) / n) * u + (double(j) / n) * v);
      m.Normals.push_back(nrm);
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const unsigned a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.Triangles.push_back({ a, b, d });
      m.Triangles.push_back({ a, d, c });
    }
  }
  return m;
}

/// A UV sphere (outward triangles), radius r, centre c, with its exact unit normals; `stacks`
/// rings of `slices` points from pole to pole (the poles' rings are degenerate, their triangles
/// left out).
inline vtkShadingCore::ReferenceMesh Sphere(const glm::dvec3& c, double r, int slices, int stacks)
{
  const double pi = 3.14159265358979323846; // on purpose not vtkShadingCore::Pi
  vtkShadingCore::ReferenceMesh m;
  for (int j = 0; j <= stacks; ++j)
  {
    const double t = pi * j / stacks;
    for (int i = 0; i < slices; ++i)
    {
      const double p = 2.0 * pi * i / slices;
      const glm::dvec3 n(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
      m.Points.push_back(c + r * n);
      m.Normals.push_back(n);
    }
  }
  for (int j = 0; j < stacks; ++j)
  {
    for (int i = 0; i < slices; ++i)
    {
      const unsigned a = j * slices + i, b = j * slices + (i + 1) % slices, c2 = a + slices,
                     d = b + slices;
      if (j > 0)
      {
        m.Triangles.push_back({ a, c2, b });
      }
      if (j + 1 < stacks)
      {
        m.Triangles.push_back({ b, c2, d });
      }
    }
  }
  return m;
}

/// A torus (closed, its centre outside it) around the z axis through c: radii R and r.
inline vtkShadingCore::ReferenceMesh Torus(const glm::dvec3& c, double R, double r, int n, int k)
{
  const double pi = 3.14159265358979323846;
  vtkShadingCore::ReferenceMesh m;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * pi * i / n;
    for (int j = 0; j < k; ++j)
    {
      const double b = 2.0 * pi * j / k;
      const glm::dvec3 n0(std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b));
      m.Points.push_back(c + R * glm::dvec3(std::cos(a), std::sin(a), 0.0) + r * n0);
      m.Normals.push_back(n0);
    }
  }
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < k; ++j)
    {
      const unsigned a = i * k + j, b = ((i + 1) % n) * k + j, c2 = i * k + (j + 1) % k,
                     d = ((i + 1) % n) * k + (j + 1) % k;
      m.Triangles.push_back({ a, b, d });
      m.Triangles.push_back({ a, d, c2 });
    }
  }
  return m;
}

/// An axis-aligned box [lo, hi], closed: 8 corners, 12 outward triangles, face normals unset
/// (zero: the face normal is used).
inline vtkShadingCore::ReferenceMesh Box(const glm::dvec3& lo, const glm::dvec3& hi)
{
  vtkShadingCore::ReferenceMesh m;
  for (int k = 0; k < 8; ++k)
  {
    m.Points.push_back(glm::dvec3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z));
    m.Normals.push_back(glm::dvec3(0.0));
  }
  const unsigned quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    m.Triangles.push_back({ q[0], q[1], q[2] });
    m.Triangles.push_back({ q[0], q[2], q[3] });
  }
  return m;
}

} // namespace vtkShadingCoreTest

#endif
