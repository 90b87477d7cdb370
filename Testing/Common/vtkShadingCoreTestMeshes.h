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
