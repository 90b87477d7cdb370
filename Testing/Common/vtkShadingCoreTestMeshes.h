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

} // namespace vtkShadingCoreTest

#endif
