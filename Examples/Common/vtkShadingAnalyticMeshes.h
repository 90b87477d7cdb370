// SPDX-License-Identifier: BSD-3-Clause
/**
 * Analytic test surfaces with exact normals, shared by the study, the tests and the benchmarks.
 *
 * Each generator builds a triangulated vtkPolyData (float points) and an exact unit normal per
 * point:
 * - UV sphere with pole fans (the topology and point order of vtkSphereSource);
 * - ellipsoid (the sphere's grid scaled per axis);
 * - torus (periodic grid).
 * "Jittered" moves every non-pole grid point by up to `jitter` grid cells in parameter space,
 * so the mesh is irregular while the points stay exactly on the surface. Keep jitter below 0.25:
 * with independent moves of up to j cells a triangle keeps its orientation only while
 * (2j)^2 < (1 - 2j)^2, so larger jitter folds some triangles over.
 *
 *   vtkShadingExamples::AnalyticMesh m = vtkShadingExamples::Sphere(64, 33, 0.2);
 *   // ... compute normals of m.Mesh ...
 *   vtkShadingExamples::AngularError e = vtkShadingExamples::CompareNormals(normals, m.Normals);
 *
 * (Namespace vtkShadingExamples; they were in Testing/Common before.)
 */
#ifndef vtkShadingAnalyticMeshes_h
#define vtkShadingAnalyticMeshes_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataArray;

namespace vtkShadingExamples
{

/// A triangle mesh of an analytic surface and its exact normals.
struct AnalyticMesh
{
  vtkSmartPointer<vtkPolyData> Mesh;
  std::vector<double> Normals; // exact unit normal per point, 3 per point
  std::string Name;
};

/// UV sphere of `radius`: nTheta points around, nPhi rings from pole to pole (poles included).
AnalyticMesh Sphere(int nTheta, int nPhi, double jitter = 0.0, double radius = 1.0);

/// Ellipsoid of semi-axes a, b, c (x, y, z) on the sphere's grid.
AnalyticMesh Ellipsoid(
  int nTheta, int nPhi, double jitter = 0.0, double a = 1.5, double b = 1.0, double c = 0.6);

/// Torus of major radius R and minor radius r around the z axis, nU x nV grid.
AnalyticMesh Torus(int nU, int nV, double jitter = 0.0, double R = 1.0, double r = 0.4);

/**
 * A copy of `in` (points and polys) whose points are renumbered by a fixed pseudo-random
 * permutation: new id perm[i] holds old point i. The cells keep their order.
 */
vtkSmartPointer<vtkPolyData> PermutePoints(
  vtkPolyData* in, std::vector<vtkIdType>* permOut = nullptr);

/// Mean and max angle (degrees) between a computed normal array and the exact normals.
struct AngularError
{
  double Mean = 0.0;
  double Max = 0.0;
  long long Invalid = 0; // points whose normal is not finite
};

/// The angular error of `normals` (one tuple per point) against `exact` (3 per point).
AngularError CompareNormals(vtkDataArray* normals, const std::vector<double>& exact);

} // namespace vtkShadingExamples

#endif
