// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingAnalyticMeshes.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkShadingFloat.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace vtkShadingExamples
{

namespace
{
/// Small deterministic hash-based random numbers in [-1, 1).
double Jitter(uint64_t i, uint64_t salt)
{
  uint64_t x = i * 0x9E3779B97F4A7C15ull + salt * 0xBF58476D1CE4E5B9ull + 0x94D049BB133111EBull;
  x ^= x >> 31;
  x *= 0xD6E8FEB86659FD93ull;
  x ^= x >> 29;
  return static_cast<double>(x >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/// Appends the quad (a, b, c, d) as the triangles (a, b, d) and (d, b, c).
void InsertQuadAsTriangles(vtkCellArray* polys, vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType d)
{
  const vtkIdType t1[3] = { a, b, d };
  const vtkIdType t2[3] = { d, b, c };
  polys->InsertNextCell(3, t1);
  polys->InsertNextCell(3, t2);
}

/**
 * Sphere-topology grid (poles + nTheta x (nPhi-2) ring points), mapped by `map(theta, phi, p, n)`.
 * Point and triangle order follow vtkSphereSource.
 */
template <typename MapFn>
AnalyticMesh SphereTopology(int nTheta, int nPhi, double jitter, MapFn map, const std::string& name)
{
  AnalyticMesh m;
  m.Name = name;
  const double pi = vtkShadingCore::Pi;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToFloat();
  const int rings = nPhi - 2;
  pts->SetNumberOfPoints(2 + static_cast<vtkIdType>(nTheta) * rings);
  m.Normals.resize(3 * pts->GetNumberOfPoints());
  double p[3], n[3];
  map(0.0, 0.0, p, n);
  pts->SetPoint(0, p);
  std::copy(n, n + 3, m.Normals.begin());
  map(0.0, pi, p, n);
  pts->SetPoint(1, p);
  std::copy(n, n + 3, m.Normals.begin() + 3);
  const double dT = 2.0 * pi / nTheta, dP = pi / (nPhi - 1);
  for (int i = 0; i < nTheta; ++i)
  {
    for (int j = 0; j < rings; ++j)
    {
      const vtkIdType id = 2 + static_cast<vtkIdType>(i) * rings + j;
      double theta = i * dT, phi = (j + 1) * dP;
      if (jitter > 0.0)
      {
        theta += jitter * dT * Jitter(id, 1);
        phi += jitter * dP * Jitter(id, 2);
      }
      map(theta, phi, p, n);
      pts->SetPoint(id, p);
      std::copy(n, n + 3, m.Normals.begin() + 3 * id);
    }
  }
  vtkNew<vtkCellArray> polys;
  auto ring = [&](int i, int j) { return 2 + static_cast<vtkIdType>(i % nTheta) * rings + j; };
  for (int i = 0; i < nTheta; ++i)
  {
    const vtkIdType t[3] = { 0, ring(i, 0), ring(i + 1, 0) };
    polys->InsertNextCell(3, t);
  }
  for (int i = 0; i < nTheta; ++i)
  {
    const vtkIdType t[3] = { 1, ring(i + 1, rings - 1), ring(i, rings - 1) };
    polys->InsertNextCell(3, t);
  }
  for (int i = 0; i < nTheta; ++i)
  {
    for (int j = 0; j + 1 < rings; ++j)
    {
      InsertQuadAsTriangles(polys, ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j));
    }
  }
  m.Mesh = vtkSmartPointer<vtkPolyData>::New();
  m.Mesh->SetPoints(pts);
  m.Mesh->SetPolys(polys);
  return m;
}
}

AnalyticMesh Sphere(int nTheta, int nPhi, double jitter, double radius)
{
  return SphereTopology(
    nTheta, nPhi, jitter,
    [radius](double t, double f, double p[3], double n[3])
    {
      n[0] = std::sin(f) * std::cos(t);
      n[1] = std::sin(f) * std::sin(t);
      n[2] = std::cos(f);
      for (int k = 0; k < 3; ++k)
      {
        p[k] = radius * n[k];
      }
    },
    jitter > 0 ? "sphere-jittered" : "sphere");
}

AnalyticMesh Ellipsoid(int nTheta, int nPhi, double jitter, double a, double b, double c)
{
  return SphereTopology(
    nTheta, nPhi, jitter,
    [a, b, c](double t, double f, double p[3], double n[3])
    {
      p[0] = a * std::sin(f) * std::cos(t);
      p[1] = b * std::sin(f) * std::sin(t);
      p[2] = c * std::cos(f);
      n[0] = p[0] / (a * a);
      n[1] = p[1] / (b * b);
      n[2] = p[2] / (c * c);
      const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int k = 0; k < 3; ++k)
      {
        n[k] /= l;
      }
    },
    jitter > 0 ? "ellipsoid-jittered" : "ellipsoid");
}

AnalyticMesh Torus(int nU, int nV, double jitter, double R, double r)
{
  AnalyticMesh m;
  m.Name = jitter > 0 ? "torus-jittered" : "torus";
  const double pi = vtkShadingCore::Pi;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToFloat();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(nU) * nV);
  m.Normals.resize(3 * pts->GetNumberOfPoints());
  for (int i = 0; i < nU; ++i)
  {
    for (int j = 0; j < nV; ++j)
    {
      const vtkIdType id = static_cast<vtkIdType>(i) * nV + j;
      double u = 2.0 * pi * i / nU, v = 2.0 * pi * j / nV;
      if (jitter > 0.0)
      {
        u += jitter * (2.0 * pi / nU) * Jitter(id, 3);
        v += jitter * (2.0 * pi / nV) * Jitter(id, 4);
      }
      const double n[3] = { std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v) };
      pts->SetPoint(id, (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
        r * std::sin(v));
      std::copy(n, n + 3, m.Normals.begin() + 3 * id);
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int i = 0; i < nU; ++i)
  {
    for (int j = 0; j < nV; ++j)
    {
      // Quad (u, v) -> (u+1, v) -> (u+1, v+1) -> (u, v+1), outward for the torus.
      const vtkIdType a = static_cast<vtkIdType>(i) * nV + j;
      const vtkIdType b = static_cast<vtkIdType>((i + 1) % nU) * nV + j;
      const vtkIdType c = static_cast<vtkIdType>((i + 1) % nU) * nV + (j + 1) % nV;
      const vtkIdType d = static_cast<vtkIdType>(i) * nV + (j + 1) % nV;
      InsertQuadAsTriangles(polys, b, c, d, a);
    }
  }
  m.Mesh = vtkSmartPointer<vtkPolyData>::New();
  m.Mesh->SetPoints(pts);
  m.Mesh->SetPolys(polys);
  return m;
}

vtkSmartPointer<vtkPolyData> PermutePoints(vtkPolyData* in, std::vector<vtkIdType>* permOut)
{
  const vtkIdType n = in->GetNumberOfPoints();
  std::vector<vtkIdType> perm(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    perm[i] = i;
  }
  for (vtkIdType i = n - 1; i > 0; --i)
  {
    const vtkIdType j = static_cast<vtkIdType>((Jitter(i, 7) + 1.0) * 0.5 * (i + 1)) % (i + 1);
    std::swap(perm[i], perm[j]);
  }
  vtkNew<vtkPoints> pts;
  pts->SetDataType(in->GetPoints()->GetDataType());
  pts->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    pts->SetPoint(perm[i], in->GetPoint(i));
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(in->GetNumberOfPolys(), in->GetPolys()->GetNumberOfConnectivityIds());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < in->GetPolys()->GetNumberOfCells(); ++c)
  {
    in->GetPolys()->GetCellAtId(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      ids->SetId(k, perm[ids->GetId(k)]);
    }
    polys->InsertNextCell(ids);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(pts);
  out->SetPolys(polys);
  if (permOut)
  {
    *permOut = std::move(perm);
  }
  return out;
}

AngularError CompareNormals(vtkDataArray* normals, const std::vector<double>& exact)
{
  AngularError e;
  const vtkIdType n = normals ? normals->GetNumberOfTuples() : 0;
  double sum = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double v[3];
    normals->GetTuple(i, v);
    const double* x = &exact[3 * i];
    const double lv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!std::isfinite(lv) || lv == 0.0)
    {
      ++e.Invalid;
      continue;
    }
    // atan2(|v x w|, v . w) is accurate at small angles, unlike acos.
    const double cx = v[1] * x[2] - v[2] * x[1], cy = v[2] * x[0] - v[0] * x[2],
                 cz = v[0] * x[1] - v[1] * x[0];
    const double ang =
      std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), v[0] * x[0] + v[1] * x[1] + v[2] * x[2]) *
      180.0 / vtkShadingCore::Pi;
    sum += ang;
    e.Max = ang > e.Max ? ang : e.Max;
  }
  e.Mean = n > 0 ? sum / static_cast<double>(n) : 0.0;
  return e;
}

} // namespace vtkShadingExamples
