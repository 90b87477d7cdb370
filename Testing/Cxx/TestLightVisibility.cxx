// SPDX-License-Identifier: BSD-3-Clause
// vtkLightVisibility against analytic answers: the exact shadow of a sphere (point and directional
// lights), 1/r^2 irradiance, spot cones, the sphere's ambient occlusion (point-to-sphere form
// factor), cell association, determinism over threads, bad input and self-shadowing.
// Every expected value is derived here from the geometry, independently of the filter.
#include "vtkLightVisibility.h"
#include "vtkShadingTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

using namespace vtkShadingTest;

namespace
{
constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// Geometry
// ---------------------------------------------------------------------------------------------

double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double Norm(const double a[3])
{
  return std::sqrt(Dot(a, a));
}

/// Distance from c to the segment [p, q].
double SegmentDistance(const double p[3], const double q[3], const double c[3])
{
  const double d[3] = { q[0] - p[0], q[1] - p[1], q[2] - p[2] };
  const double w[3] = { c[0] - p[0], c[1] - p[1], c[2] - p[2] };
  double t = Dot(w, d) / Dot(d, d);
  t = std::min(1.0, std::max(0.0, t));
  const double e[3] = { p[0] + t * d[0] - c[0], p[1] + t * d[1] - c[1], p[2] + t * d[2] - c[2] };
  return Norm(e);
}

/// Distance from c to the half-line p + s u, s >= 0 (u unit).
double HalfLineDistance(const double p[3], const double u[3], const double c[3])
{
  const double w[3] = { c[0] - p[0], c[1] - p[1], c[2] - p[2] };
  const double s = std::max(0.0, Dot(w, u));
  const double e[3] = { p[0] + s * u[0] - c[0], p[1] + s * u[1] - c[1], p[2] + s * u[2] - c[2] };
  return Norm(e);
}

/// A triangulated plane z = 0 over [-half, half]^2 with +z point normals (vtkPlaneSource's).
vtkSmartPointer<vtkPolyData> MakePlane(double half, int res)
{
  vtkNew<vtkPlaneSource> ps;
  ps->SetOrigin(-half, -half, 0.0);
  ps->SetPoint1(half, -half, 0.0);
  ps->SetPoint2(-half, half, 0.0);
  ps->SetResolution(res, res);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(ps->GetOutputPort());
  tri->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(tri->GetOutput());
  return out;
}

/// The analytic sphere and its tessellation's inscribed radius (the polyhedron, convex with its
/// vertices on the sphere, contains the ball of radius Inscribed and lies in the ball of radius R).
struct SphereSpec
{
  double Center[3] = { 0.0, 0.0, 1.0 };
  double R = 0.5;
  double Inscribed = 0.5;
  vtkSmartPointer<vtkPolyData> Mesh;
};

SphereSpec MakeSphere(double cx, double cy, double cz, double r, int theta = 128, int phi = 64)
{
  SphereSpec s;
  s.Center[0] = cx;
  s.Center[1] = cy;
  s.Center[2] = cz;
  s.R = r;
  vtkNew<vtkSphereSource> src;
  src->SetCenter(cx, cy, cz);
  src->SetRadius(r);
  src->SetThetaResolution(theta);
  src->SetPhiResolution(phi);
  src->Update();
  s.Mesh = vtkSmartPointer<vtkPolyData>::New();
  s.Mesh->DeepCopy(src->GetOutput());
  // Inscribed radius: the smallest distance from the centre to a face plane.
  double inscribed = r;
  vtkCellArray* polys = s.Mesh->GetPolys();
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    double a[3], b[3], c[3];
    s.Mesh->GetPoint(ids[0], a);
    s.Mesh->GetPoint(ids[1], b);
    s.Mesh->GetPoint(ids[2], c);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    const double len = Norm(n);
    if (!(len > 0.0))
    {
      continue;
    }
    const double w[3] = { a[0] - cx, a[1] - cy, a[2] - cz };
    inscribed = std::min(inscribed, std::fabs(Dot(w, n)) / len);
  }
  s.Inscribed = inscribed;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Lights and their analytic contribution
// ---------------------------------------------------------------------------------------------

struct LightSpec
{
  bool Positional = true;
  double Position[3] = { 0.0, 0.0, 3.0 };
  double Focal[3] = { 0.0, 0.0, 0.0 };
  double Intensity = 1.0;
  double ConeDeg = 90.0; // >= 90: not a spot
  double Exponent = 1.0;
};

vtkSmartPointer<vtkLight> MakeLight(const LightSpec& s)
{
  auto l = vtkSmartPointer<vtkLight>::New();
  l->SetPositional(s.Positional);
  l->SetPosition(s.Position[0], s.Position[1], s.Position[2]);
  l->SetFocalPoint(s.Focal[0], s.Focal[1], s.Focal[2]);
  l->SetIntensity(s.Intensity);
  l->SetConeAngle(s.ConeDeg);
  l->SetExponent(s.Exponent);
  return l;
}

LightSpec PointLight(double x, double y, double z, double intensity)
{
  LightSpec s;
  s.Positional = true;
  s.Position[0] = x;
  s.Position[1] = y;
  s.Position[2] = z;
  s.Intensity = intensity;
  s.ConeDeg = 90.0;
  return s;
}

/// Shines along focal - position = -(x, y, z).
LightSpec DirectionalLight(double x, double y, double z, double intensity)
{
  LightSpec s = PointLight(x, y, z, intensity);
  s.Positional = false;
  return s;
}

enum class Expect
{
  Lit,  // visibility 1, contribution I cos / r^2
  Dark, // visibility 0: occluded, facing away or outside the cone
  Band  // too close to a boundary to call (tessellation band, cone edge, grazing)
};

constexpr double kBand = 1e-4;        // absolute slack around the shadow boundary (scene ~ 1)
constexpr double kConeBandRad = 2e-3; // angular slack around the spot cone's edge
constexpr double kGrazingCos = 1e-3;  // |n.l| below this: grazing, not called

/// What the light does at p with unit normal n, given an optional occluding sphere.
Expect Evaluate(const LightSpec& L, const double p[3], const double n[3], const SphereSpec* sphere,
  double minDistance, double& contribution)
{
  contribution = 0.0;
  double l[3];
  double r2 = 1.0;
  if (L.Positional)
  {
    const double d[3] = { L.Position[0] - p[0], L.Position[1] - p[1], L.Position[2] - p[2] };
    r2 = Dot(d, d);
    const double r = std::sqrt(r2);
    l[0] = d[0] / r;
    l[1] = d[1] / r;
    l[2] = d[2] / r;
  }
  else
  {
    const double d[3] = { L.Position[0] - L.Focal[0], L.Position[1] - L.Focal[1],
      L.Position[2] - L.Focal[2] };
    const double r = Norm(d);
    l[0] = d[0] / r;
    l[1] = d[1] / r;
    l[2] = d[2] / r;
  }
  const double cosTheta = Dot(n, l);
  if (std::fabs(cosTheta) < kGrazingCos)
  {
    return Expect::Band;
  }
  if (cosTheta < 0.0)
  {
    return Expect::Dark;
  }
  double spot = 1.0;
  if (L.Positional && L.ConeDeg < 90.0)
  {
    double axis[3] = { L.Focal[0] - L.Position[0], L.Focal[1] - L.Position[1],
      L.Focal[2] - L.Position[2] };
    const double al = Norm(axis);
    const double c = -(l[0] * axis[0] + l[1] * axis[1] + l[2] * axis[2]) / al;
    const double angle = std::acos(std::min(1.0, std::max(-1.0, c)));
    const double cone = L.ConeDeg * kPi / 180.0;
    if (std::fabs(angle - cone) < kConeBandRad)
    {
      return Expect::Band;
    }
    if (angle > cone)
    {
      return Expect::Dark;
    }
    spot = std::pow(c, L.Exponent);
  }
  if (sphere)
  {
    double dist;
    if (L.Positional)
    {
      dist = SegmentDistance(p, L.Position, sphere->Center);
    }
    else
    {
      dist = HalfLineDistance(p, l, sphere->Center);
    }
    if (dist < sphere->Inscribed - kBand)
    {
      return Expect::Dark;
    }
    if (dist <= sphere->R + kBand)
    {
      return Expect::Band;
    }
  }
  const double falloff = L.Positional ? 1.0 / std::max(r2, minDistance * minDistance) : 1.0;
  contribution = L.Intensity * cosTheta * spot * falloff;
  return Expect::Lit;
}

// ---------------------------------------------------------------------------------------------
// Running the filter
// ---------------------------------------------------------------------------------------------

struct Config
{
  std::vector<LightSpec> Lights;
  vtkPolyData* Occluders = nullptr;
  bool Cells = false;
  int AOSamples = 0;
  double AODistance = 0.0;
  double MinimumDistance = 1e-6;
};

struct Result
{
  vtkSmartPointer<vtkPolyData> Output;
  vtkIdType Rays = 0;
  vtkIdType Invalid = 0;
  int Errors = 0;
  vtkFloatArray* Visibility = nullptr;
  vtkFloatArray* Irradiance = nullptr;
  vtkFloatArray* AO = nullptr;
};

Result RunFilter(vtkPolyData* receivers, const Config& cfg)
{
  vtkNew<vtkLightVisibility> f;
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(f);
  f->SetInputData(receivers);
  if (cfg.Occluders)
  {
    f->SetOccluderData(cfg.Occluders);
  }
  for (const auto& l : cfg.Lights)
  {
    f->AddLight(MakeLight(l));
  }
  if (cfg.Cells)
  {
    f->SetAssociationToCells();
  }
  f->SetAmbientOcclusionSamples(cfg.AOSamples);
  f->SetAmbientOcclusionDistance(cfg.AODistance);
  f->SetMinimumDistance(cfg.MinimumDistance);
  f->Update();
  Result r;
  r.Output = vtkSmartPointer<vtkPolyData>::New();
  r.Output->ShallowCopy(f->GetOutput());
  r.Rays = f->GetNumberOfRaysLastExecute();
  r.Invalid = f->GetNumberOfInvalidPointsLastExecute();
  r.Errors = static_cast<int>(catcher->Errors.size());
  vtkFieldData* fd = cfg.Cells ? static_cast<vtkFieldData*>(r.Output->GetCellData())
                               : static_cast<vtkFieldData*>(r.Output->GetPointData());
  r.Visibility = vtkFloatArray::SafeDownCast(fd->GetAbstractArray("LightVisibility"));
  r.Irradiance = vtkFloatArray::SafeDownCast(fd->GetAbstractArray("Irradiance"));
  r.AO = vtkFloatArray::SafeDownCast(fd->GetAbstractArray("AmbientOcclusion"));
  return r;
}

/// Where the filter evaluates: the points with their normals, or the cell centroids with their
/// face normals.
void SamplePosition(vtkPolyData* pd, bool cells, vtkIdType i, double p[3], double n[3])
{
  if (!cells)
  {
    pd->GetPoint(i, p);
    vtkDataArray* normals = pd->GetPointData()->GetNormals();
    if (normals)
    {
      normals->GetTuple(i, n);
      const double len = Norm(n);
      for (int k = 0; k < 3; ++k)
      {
        n[k] /= len;
      }
    }
    else
    {
      n[0] = 0.0;
      n[1] = 0.0;
      n[2] = 1.0;
    }
    return;
  }
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  pd->GetCellPoints(i, npts, ids);
  double pts[3][3];
  p[0] = p[1] = p[2] = 0.0;
  for (int j = 0; j < 3; ++j)
  {
    pd->GetPoint(ids[j], pts[j]);
    for (int k = 0; k < 3; ++k)
    {
      p[k] += pts[j][k] / 3.0;
    }
  }
  const double u[3] = { pts[1][0] - pts[0][0], pts[1][1] - pts[0][1], pts[1][2] - pts[0][2] };
  const double v[3] = { pts[2][0] - pts[0][0], pts[2][1] - pts[0][1], pts[2][2] - pts[0][2] };
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  const double len = Norm(n);
  for (int k = 0; k < 3; ++k)
  {
    n[k] /= len;
  }
}

struct Agreement
{
  std::vector<int> Lit, Dark, Band, Mismatch;
  int IrradianceChecked = 0;
  int IrradianceBad = 0;
  double WorstRel = 0.0;
};

/// Compares the filter's visibility (per light) and irradiance with the analytic answer on the
/// samples [first, last) of `pd`.
Agreement Compare(vtkPolyData* pd, const Result& r, const Config& cfg, const SphereSpec* sphere,
  vtkIdType first = 0, vtkIdType last = -1)
{
  const size_t nl = cfg.Lights.size();
  Agreement a;
  a.Lit.assign(nl, 0);
  a.Dark.assign(nl, 0);
  a.Band.assign(nl, 0);
  a.Mismatch.assign(nl, 0);
  if (last < 0)
  {
    last = cfg.Cells ? pd->GetNumberOfCells() : pd->GetNumberOfPoints();
  }
  for (vtkIdType i = first; i < last; ++i)
  {
    double p[3], n[3];
    SamplePosition(pd, cfg.Cells, i, p, n);
    bool callable = true;
    double expected = 0.0;
    for (size_t k = 0; k < nl; ++k)
    {
      double c = 0.0;
      const Expect e = Evaluate(cfg.Lights[k], p, n, sphere, cfg.MinimumDistance, c);
      const double vis = r.Visibility->GetComponent(i, static_cast<int>(k));
      if (e == Expect::Band)
      {
        ++a.Band[k];
        callable = false;
        continue;
      }
      const double want = e == Expect::Lit ? 1.0 : 0.0;
      (e == Expect::Lit ? a.Lit : a.Dark)[k]++;
      if (vis != want)
      {
        ++a.Mismatch[k];
      }
      expected += c;
    }
    if (!callable)
    {
      continue;
    }
    const double got = r.Irradiance->GetValue(i);
    ++a.IrradianceChecked;
    if (expected == 0.0)
    {
      if (got != 0.0)
      {
        ++a.IrradianceBad;
      }
      continue;
    }
    const double rel = std::fabs(got - expected) / expected;
    a.WorstRel = std::max(a.WorstRel, rel);
    if (!(rel <= 1e-4))
    {
      ++a.IrradianceBad;
    }
  }
  return a;
}

void Report(const char* what, const Agreement& a)
{
  for (size_t k = 0; k < a.Lit.size(); ++k)
  {
    std::printf("[%s] light %zu: lit %d, dark %d, band (not called) %d, mismatches %d\n", what, k,
      a.Lit[k], a.Dark[k], a.Band[k], a.Mismatch[k]);
  }
  std::printf("[%s] irradiance: %d checked, %d off by > 1e-4 relative, worst relative error %.3g\n",
    what, a.IrradianceChecked, a.IrradianceBad, a.WorstRel);
}

bool ArraysPresent(const Result& r, vtkIdType tuples, int lights)
{
  return r.Visibility && r.Irradiance && r.Visibility->GetNumberOfTuples() == tuples &&
    r.Visibility->GetNumberOfComponents() == lights &&
    r.Irradiance->GetNumberOfTuples() == tuples && r.Irradiance->GetNumberOfComponents() == 1;
}

bool BitwiseEqual(vtkFloatArray* a, vtkFloatArray* b)
{
  return a && b && a->GetNumberOfValues() == b->GetNumberOfValues() &&
    a->GetNumberOfComponents() == b->GetNumberOfComponents() &&
    std::memcmp(a->GetPointer(0), b->GetPointer(0), sizeof(float) * a->GetNumberOfValues()) == 0;
}
} // namespace

// ---------------------------------------------------------------------------------------------

TEST(LightVisibility, DefaultsAndSetters)
{
  vtkNew<vtkLightVisibility> f;
  EXPECT_EQ(f->GetAssociation(), vtkLightVisibility::POINTS);
  EXPECT_EQ(f->GetAmbientOcclusionSamples(), 0);
  EXPECT_EQ(f->GetAmbientOcclusionDistance(), 0.0);
  EXPECT_EQ(f->GetMinimumDistance(), 1e-6);
  EXPECT_EQ(f->GetNumberOfRaysLastExecute(), 0);
  EXPECT_EQ(f->GetNumberOfInvalidPointsLastExecute(), 0);
  f->SetAssociationToCells();
  EXPECT_EQ(f->GetAssociation(), vtkLightVisibility::CELLS);
  f->SetAssociation(7); // clamped
  EXPECT_EQ(f->GetAssociation(), vtkLightVisibility::CELLS);
  ASSERT_NE(f->GetLights(), nullptr);
  EXPECT_EQ(f->GetLights()->GetNumberOfItems(), 0);
  vtkNew<vtkLight> a;
  vtkNew<vtkLight> b;
  f->AddLight(a);
  f->AddLight(b);
  EXPECT_EQ(f->GetLights()->GetNumberOfItems(), 2);
  EXPECT_EQ(f->GetLights()->GetItemAsObject(0), a.GetPointer());
  EXPECT_EQ(f->GetLights()->GetItemAsObject(1), b.GetPointer());
  f->RemoveAllLights();
  EXPECT_EQ(f->GetLights()->GetNumberOfItems(), 0);
  std::ostringstream os;
  f->Print(os);
  EXPECT_FALSE(os.str().empty());
}

// 1. A point light above a sphere above a plane: the exact shadow and I cos / r^2.
TEST(LightVisibility, PointLightShadowOfSphereOnPlane)
{
  auto plane = MakePlane(2.0, 120);
  SphereSpec sphere = MakeSphere(0.0, 0.0, 1.0, 0.5);
  Config cfg;
  cfg.Lights = { PointLight(0.0, 0.0, 3.0, 2.0) };
  cfg.Occluders = sphere.Mesh;
  Result r = RunFilter(plane, cfg);
  EXPECT_EQ(r.Errors, 0);
  ASSERT_TRUE(ArraysPresent(r, plane->GetNumberOfPoints(), 1));
  EXPECT_EQ(r.AO, nullptr) << "AmbientOcclusion only with samples > 0";
  EXPECT_EQ(r.Output->GetNumberOfPoints(), plane->GetNumberOfPoints());
  EXPECT_EQ(r.Output->GetNumberOfCells(), plane->GetNumberOfCells());
  Agreement a = Compare(plane, r, cfg, &sphere);
  std::printf("[point light] sphere R %.4f, inscribed %.6f\n", sphere.R, sphere.Inscribed);
  Report("point light", a);
  EXPECT_EQ(a.Mismatch[0], 0);
  EXPECT_GT(a.Lit[0], 5000);
  EXPECT_GT(a.Dark[0], 500);
  EXPECT_LT(a.Band[0], a.Dark[0] / 5);
  EXPECT_EQ(a.IrradianceBad, 0) << "worst relative error " << a.WorstRel;
  EXPECT_GT(r.Rays, 0);
}

// 2. A directional light: the orthographic shadow of the sphere, no falloff.
TEST(LightVisibility, DirectionalLightShadowOfSphereOnPlane)
{
  auto plane = MakePlane(2.0, 120);
  SphereSpec sphere = MakeSphere(0.0, 0.0, 1.0, 0.5);
  Config cfg;
  cfg.Lights = { DirectionalLight(0.6, 0.3, 2.0, 1.5) };
  cfg.Occluders = sphere.Mesh;
  Result r = RunFilter(plane, cfg);
  EXPECT_EQ(r.Errors, 0);
  ASSERT_TRUE(ArraysPresent(r, plane->GetNumberOfPoints(), 1));
  Agreement a = Compare(plane, r, cfg, &sphere);
  Report("directional", a);
  EXPECT_EQ(a.Mismatch[0], 0);
  EXPECT_GT(a.Lit[0], 5000);
  EXPECT_GT(a.Dark[0], 500);
  EXPECT_LT(a.Band[0], a.Dark[0] / 5);
  EXPECT_EQ(a.IrradianceBad, 0) << "worst relative error " << a.WorstRel;
  // No falloff: every lit point of the plane gets the same I l_z.
  const double lz = 2.0 / std::sqrt(0.36 + 0.09 + 4.0);
  int lit = 0;
  for (vtkIdType i = 0; i < r.Irradiance->GetNumberOfTuples(); ++i)
  {
    if (r.Visibility->GetValue(i) == 1.0f)
    {
      ++lit;
      EXPECT_NEAR(r.Irradiance->GetValue(i), 1.5 * lz, 1.5 * lz * 1e-4) << i;
    }
  }
  EXPECT_GT(lit, 5000);
}

// 3. A spot: nothing outside the cone; inside I cos c^e / r^2.
TEST(LightVisibility, SpotCone)
{
  auto plane = MakePlane(2.0, 120);
  LightSpec spot = PointLight(0.0, 0.0, 2.0, 3.0);
  spot.Focal[0] = 0.4;
  spot.Focal[1] = 0.2;
  spot.Focal[2] = 0.0;
  spot.ConeDeg = 20.0;
  spot.Exponent = 2.0;
  Config cfg;
  cfg.Lights = { spot };
  Result r = RunFilter(plane, cfg);
  EXPECT_EQ(r.Errors, 0);
  ASSERT_TRUE(ArraysPresent(r, plane->GetNumberOfPoints(), 1));
  Agreement a = Compare(plane, r, cfg, nullptr);
  Report("spot 20 deg, exponent 2", a);
  EXPECT_EQ(a.Mismatch[0], 0);
  EXPECT_GT(a.Lit[0], 1000);
  EXPECT_GT(a.Dark[0], 5000);
  EXPECT_EQ(a.IrradianceBad, 0) << "worst relative error " << a.WorstRel;
  // Outside the cone: exactly zero.
  int outside = 0;
  for (vtkIdType i = 0; i < plane->GetNumberOfPoints(); ++i)
  {
    double p[3], n[3], c;
    SamplePosition(plane, false, i, p, n);
    if (Evaluate(spot, p, n, nullptr, cfg.MinimumDistance, c) == Expect::Dark)
    {
      ++outside;
      EXPECT_EQ(r.Visibility->GetValue(i), 0.0f) << i;
      EXPECT_EQ(r.Irradiance->GetValue(i), 0.0f) << i;
    }
  }
  EXPECT_GT(outside, 5000);
}

// r^2 is clamped at MinimumDistance^2: a light a hair above the plane stays finite.
TEST(LightVisibility, MinimumDistanceClamp)
{
  auto plane = MakePlane(1.0, 40);
  double p0[3];
  plane->GetPoint(plane->GetNumberOfPoints() / 2, p0);
  Config cfg;
  cfg.Lights = { PointLight(p0[0], p0[1], p0[2] + 1e-3, 1.0) };
  cfg.MinimumDistance = 1e-2;
  Result r = RunFilter(plane, cfg);
  EXPECT_EQ(r.Errors, 0);
  ASSERT_TRUE(ArraysPresent(r, plane->GetNumberOfPoints(), 1));
  EXPECT_NEAR(r.Irradiance->GetValue(plane->GetNumberOfPoints() / 2), 1e4, 1.0);
  int checked = 0;
  for (vtkIdType i = 0; i < plane->GetNumberOfPoints(); ++i)
  {
    double p[3], n[3], c;
    SamplePosition(plane, false, i, p, n);
    const double dx = p[0] - p0[0], dy = p[1] - p0[1];
    if (dx * dx + dy * dy > 0.2 * 0.2)
    {
      continue;
    }
    ASSERT_EQ(Evaluate(cfg.Lights[0], p, n, nullptr, cfg.MinimumDistance, c), Expect::Lit);
    EXPECT_NEAR(r.Irradiance->GetValue(i), c, 1e-4 * c) << i;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

// 4. Ambient occlusion under a sphere: 1 - (h R^2 / d^3) (the point-to-sphere form factor
// cos(beta) (R/d)^2 for a sphere above the horizon); 1 - (R/h)^2 straight beneath.
TEST(LightVisibility, AmbientOcclusionUnderSphere)
{
  auto plane = MakePlane(1.5, 60);
  SphereSpec sphere = MakeSphere(0.0, 0.0, 1.0, 0.5);
  Config cfg;
  cfg.Occluders = sphere.Mesh;
  cfg.AOSamples = 1024;
  cfg.AODistance = 100.0;
  Result r = RunFilter(plane, cfg);
  EXPECT_EQ(r.Errors, 0) << "AO alone (no lights) is valid input";
  ASSERT_NE(r.AO, nullptr);
  ASSERT_EQ(r.AO->GetNumberOfTuples(), plane->GetNumberOfPoints());
  ASSERT_EQ(r.AO->GetNumberOfComponents(), 1);
  double sumAbs = 0.0, sumSigned = 0.0, worst = 0.0, worstBeneath = 0.0;
  int beneath = 0, notFraction = 0;
  const vtkIdType n = plane->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    plane->GetPoint(i, p);
    const double h = sphere.Center[2] - p[2];
    const double dx = sphere.Center[0] - p[0], dy = sphere.Center[1] - p[1];
    const double d = std::sqrt(dx * dx + dy * dy + h * h);
    const double expected = 1.0 - h * sphere.R * sphere.R / (d * d * d);
    const double got = r.AO->GetValue(i);
    const double err = got - expected;
    sumAbs += std::fabs(err);
    sumSigned += err;
    worst = std::max(worst, std::fabs(err));
    const double k = got * cfg.AOSamples;
    if (std::fabs(k - std::round(k)) > 1e-2)
    {
      ++notFraction;
    }
    if (dx * dx + dy * dy < 0.15 * 0.15)
    {
      ++beneath;
      worstBeneath = std::max(worstBeneath, std::fabs(err));
      EXPECT_NEAR(got, 1.0 - (sphere.R / h) * (sphere.R / h), 0.03) << i;
    }
  }
  std::printf("[AO, 1024 samples] beneath (%d points): worst |AO - (1 - (R/h)^2 ...)| %.4f; all "
              "%lld points: mean |err| %.4f, mean signed err %.5f, worst %.4f\n",
    beneath, worstBeneath, static_cast<long long>(n), sumAbs / n, sumSigned / n, worst);
  EXPECT_GT(beneath, 10);
  EXPECT_LT(sumAbs / n, 0.01);
  EXPECT_LT(std::fabs(sumSigned / n), 0.005);
  EXPECT_LT(worst, 0.05);
  EXPECT_EQ(notFraction, 0) << "AO is a fraction k / samples";
  EXPECT_GT(r.Rays, 0);
}

// Ambient occlusion's ray length: rays shorter than the gap see nothing; the default is a tenth
// of the joint bounding diagonal of receivers and occluders.
TEST(LightVisibility, AmbientOcclusionDistance)
{
  auto plane = MakePlane(1.5, 30);
  SphereSpec sphere = MakeSphere(0.0, 0.0, 1.0, 0.5);
  Config cfg;
  cfg.Occluders = sphere.Mesh;
  cfg.AOSamples = 256;
  cfg.AODistance = 0.3; // the sphere is >= 0.5 away from every plane point
  Result shortRays = RunFilter(plane, cfg);
  ASSERT_NE(shortRays.AO, nullptr);
  for (vtkIdType i = 0; i < shortRays.AO->GetNumberOfTuples(); ++i)
  {
    EXPECT_EQ(shortRays.AO->GetValue(i), 1.0f) << i;
  }
  // A tiny far sphere stretches the joint box to z = 30.1: diagonal ~30.4, default rays ~3.04,
  // long enough to reach the big sphere from beneath (receivers alone would give ~0.42).
  SphereSpec far = MakeSphere(0.0, 0.0, 30.0, 0.1, 16, 8);
  vtkNew<vtkAppendPolyData> app;
  app->AddInputData(sphere.Mesh);
  app->AddInputData(far.Mesh);
  app->Update();
  cfg.Occluders = app->GetOutput();
  cfg.AODistance = 0.0;
  Result def = RunFilter(plane, cfg);
  EXPECT_EQ(def.Errors, 0);
  ASSERT_NE(def.AO, nullptr);
  int beneath = 0;
  for (vtkIdType i = 0; i < plane->GetNumberOfPoints(); ++i)
  {
    double p[3];
    plane->GetPoint(i, p);
    if (p[0] * p[0] + p[1] * p[1] < 0.2 * 0.2)
    {
      ++beneath;
      const double h = 1.0;
      const double d3 = std::pow(p[0] * p[0] + p[1] * p[1] + h * h, 1.5);
      EXPECT_NEAR(def.AO->GetValue(i), 1.0 - h * 0.25 / d3, 0.05) << i;
    }
  }
  EXPECT_GT(beneath, 3);
}

// An open plane alone occludes nothing: AO exactly 1.
TEST(LightVisibility, AmbientOcclusionOpenPlaneIsOne)
{
  auto plane = MakePlane(1.0, 40);
  Config cfg;
  cfg.AOSamples = 64;
  cfg.AODistance = 10.0;
  Result r = RunFilter(plane, cfg);
  EXPECT_EQ(r.Errors, 0);
  ASSERT_NE(r.AO, nullptr);
  ASSERT_EQ(r.AO->GetNumberOfTuples(), plane->GetNumberOfPoints());
  int notOne = 0;
  for (vtkIdType i = 0; i < r.AO->GetNumberOfTuples(); ++i)
  {
    notOne += r.AO->GetValue(i) != 1.0f;
  }
  std::printf("[AO open plane] %d of %lld points not exactly 1\n", notOne,
    static_cast<long long>(r.AO->GetNumberOfTuples()));
  EXPECT_EQ(notOne, 0);
}

// 5. Cell association: centroids and face normals, arrays in the cell data; two lights in the
// order added, the irradiance their sum.
TEST(LightVisibility, CellsAssociationTwoLights)
{
  auto plane = MakePlane(2.0, 60);
  SphereSpec sphere = MakeSphere(0.0, 0.0, 1.0, 0.5);
  Config cfg;
  cfg.Lights = { PointLight(0.0, 0.0, 3.0, 2.0), DirectionalLight(0.6, 0.3, 2.0, 1.5) };
  cfg.Occluders = sphere.Mesh;
  cfg.Cells = true;
  cfg.AOSamples = 16;
  Result r = RunFilter(plane, cfg);
  EXPECT_EQ(r.Errors, 0);
  ASSERT_TRUE(ArraysPresent(r, plane->GetNumberOfCells(), 2));
  ASSERT_NE(r.AO, nullptr);
  EXPECT_EQ(r.AO->GetNumberOfTuples(), plane->GetNumberOfCells());
  EXPECT_EQ(r.Output->GetPointData()->GetAbstractArray("LightVisibility"), nullptr);
  EXPECT_EQ(r.Output->GetPointData()->GetAbstractArray("Irradiance"), nullptr);
  EXPECT_EQ(r.Output->GetPointData()->GetAbstractArray("AmbientOcclusion"), nullptr);
  Agreement a = Compare(plane, r, cfg, &sphere);
  Report("cells, two lights", a);
  for (int k = 0; k < 2; ++k)
  {
    EXPECT_EQ(a.Mismatch[k], 0) << "light " << k;
    EXPECT_GT(a.Lit[k], 2000) << "light " << k;
    EXPECT_GT(a.Dark[k], 200) << "light " << k;
  }
  EXPECT_EQ(a.IrradianceBad, 0) << "worst relative error " << a.WorstRel;
  // The two shadows are in different places: some cell is lit by one light only, each way.
  int onlyFirst = 0, onlySecond = 0;
  for (vtkIdType i = 0; i < r.Visibility->GetNumberOfTuples(); ++i)
  {
    const float v0 = r.Visibility->GetComponent(i, 0), v1 = r.Visibility->GetComponent(i, 1);
    onlyFirst += v0 == 1.0f && v1 == 0.0f;
    onlySecond += v0 == 0.0f && v1 == 1.0f;
  }
  EXPECT_GT(onlyFirst, 20);
  EXPECT_GT(onlySecond, 20);
}

// 6. Determinism: run to run and over thread counts, bitwise.
TEST(LightVisibility, DeterministicOverRunsAndThreads)
{
  auto plane = MakePlane(2.0, 80);
  SphereSpec sphere = MakeSphere(0.0, 0.0, 1.0, 0.5);
  Config cfg;
  cfg.Lights = { PointLight(0.3, -0.2, 3.0, 2.0), DirectionalLight(0.6, 0.3, 2.0, 1.5) };
  cfg.Occluders = sphere.Mesh;
  cfg.AOSamples = 64;
  cfg.AODistance = 5.0;
  vtkSMPTools::Initialize(1);
  Result ref = RunFilter(plane, cfg);
  ASSERT_TRUE(ArraysPresent(ref, plane->GetNumberOfPoints(), 2));
  ASSERT_NE(ref.AO, nullptr);
  Result again = RunFilter(plane, cfg);
  EXPECT_TRUE(BitwiseEqual(ref.Visibility, again.Visibility));
  EXPECT_TRUE(BitwiseEqual(ref.Irradiance, again.Irradiance));
  EXPECT_TRUE(BitwiseEqual(ref.AO, again.AO));
  EXPECT_EQ(ref.Rays, again.Rays);
  for (int threads : { 2, 4 })
  {
    vtkSMPTools::Initialize(threads);
    std::printf("[determinism] asked for %d threads, vtkSMPTools estimates %d\n", threads,
      vtkSMPTools::GetEstimatedNumberOfThreads());
    Result t = RunFilter(plane, cfg);
    EXPECT_TRUE(BitwiseEqual(ref.Visibility, t.Visibility)) << threads << " threads";
    EXPECT_TRUE(BitwiseEqual(ref.Irradiance, t.Irradiance)) << threads << " threads";
    EXPECT_TRUE(BitwiseEqual(ref.AO, t.AO)) << threads << " threads";
    EXPECT_EQ(ref.Rays, t.Rays) << threads << " threads";
  }
  vtkSMPTools::Initialize(0);
  std::printf("[determinism] %lld rays per run, identical for 1, 1, 2, 4 threads\n",
    static_cast<long long>(ref.Rays));
}

// The MTime includes the lights': changing a light after Update re-executes.
TEST(LightVisibility, LightChangeReexecutes)
{
  auto plane = MakePlane(1.0, 10);
  vtkNew<vtkLightVisibility> f;
  f->SetInputData(plane);
  auto light = MakeLight(PointLight(0.0, 0.0, 2.0, 1.0));
  f->AddLight(light);
  f->Update();
  auto* e1 = vtkFloatArray::SafeDownCast(f->GetOutput()->GetPointData()->GetArray("Irradiance"));
  ASSERT_NE(e1, nullptr);
  const float before = e1->GetValue(0);
  light->SetIntensity(3.0);
  f->Update();
  auto* e2 = vtkFloatArray::SafeDownCast(f->GetOutput()->GetPointData()->GetArray("Irradiance"));
  ASSERT_NE(e2, nullptr);
  EXPECT_NEAR(e2->GetValue(0), 3.0 * before, 1e-5 * before);
}

// 7. Bad input.
TEST(LightVisibility, NoLightsAndNoAOIsOneError)
{
  auto plane = MakePlane(1.0, 10);
  vtkNew<vtkLightVisibility> f;
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(f);
  vtkNew<MessageCatcher> execCatcher; // a failed RequestData would be reported by the executive
  execCatcher->Watch(f->GetExecutive());
  f->SetInputData(plane);
  f->Update();
  EXPECT_EQ(catcher->Errors.size(), 1u);
  EXPECT_EQ(execCatcher->Errors.size(), 0u) << "RequestData returns 1";
  vtkPolyData* out = f->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), plane->GetNumberOfPoints());
  EXPECT_EQ(out->GetNumberOfCells(), plane->GetNumberOfCells());
  for (const char* name : { "LightVisibility", "Irradiance", "AmbientOcclusion" })
  {
    EXPECT_EQ(out->GetPointData()->GetAbstractArray(name), nullptr) << name;
    EXPECT_EQ(out->GetCellData()->GetAbstractArray(name), nullptr) << name;
  }
  EXPECT_EQ(f->GetNumberOfRaysLastExecute(), 0);
}

TEST(LightVisibility, NonFinitePointsGetZero)
{
  for (bool withNormals : { true, false })
  {
    for (bool cells : { false, true })
    {
      auto plane = MakePlane(1.0, 20);
      if (!withNormals)
      {
        plane->GetPointData()->SetNormals(nullptr);
      }
      const vtkIdType nanId = 50, infId = 200;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const double inf = std::numeric_limits<double>::infinity();
      plane->GetPoints()->SetPoint(nanId, nan, 0.0, 0.0);
      plane->GetPoints()->SetPoint(infId, 0.1, inf, 0.0);
      plane->Modified();
      Config cfg;
      cfg.Lights = { PointLight(0.0, 0.0, 2.0, 1.0), DirectionalLight(0.0, 0.0, 1.0, 1.0) };
      cfg.AOSamples = 16;
      cfg.Cells = cells;
      Result r = RunFilter(plane, cfg);
      const vtkIdType tuples = cells ? plane->GetNumberOfCells() : plane->GetNumberOfPoints();
      ASSERT_TRUE(ArraysPresent(r, tuples, 2)) << withNormals << cells;
      ASSERT_NE(r.AO, nullptr);
      EXPECT_TRUE(AllFinite(r.Visibility));
      EXPECT_TRUE(AllFinite(r.Irradiance));
      EXPECT_TRUE(AllFinite(r.AO));
      std::printf("[non-finite, normals %d, cells %d] invalid count %lld\n", withNormals, cells,
        static_cast<long long>(r.Invalid));
      if (!cells)
      {
        for (vtkIdType id : { nanId, infId })
        {
          EXPECT_EQ(r.Irradiance->GetValue(id), 0.0f) << id;
          EXPECT_EQ(r.Visibility->GetComponent(id, 0), 0.0f) << id;
          EXPECT_EQ(r.Visibility->GetComponent(id, 1), 0.0f) << id;
          EXPECT_EQ(r.AO->GetValue(id), 0.0f) << id;
        }
        if (withNormals)
        {
          EXPECT_EQ(r.Invalid, 2);
        }
        else
        {
          EXPECT_GE(r.Invalid, 2);
        }
        // Points far from the bad ones are still lit.
        EXPECT_GT(r.Irradiance->GetValue(plane->GetNumberOfPoints() - 1), 0.0f);
      }
      else
      {
        EXPECT_GE(r.Invalid, 2);
        int touching = 0;
        for (vtkIdType c = 0; c < plane->GetNumberOfCells(); ++c)
        {
          vtkIdType npts = 0;
          const vtkIdType* ids = nullptr;
          plane->GetCellPoints(c, npts, ids);
          bool bad = false;
          for (vtkIdType j = 0; j < npts; ++j)
          {
            bad = bad || ids[j] == nanId || ids[j] == infId;
          }
          if (bad)
          {
            ++touching;
            EXPECT_EQ(r.Irradiance->GetValue(c), 0.0f) << c;
            EXPECT_EQ(r.AO->GetValue(c), 0.0f) << c;
          }
        }
        EXPECT_GT(touching, 0);
      }
    }
  }
}

TEST(LightVisibility, EmptyInputGivesEmptyOutput)
{
  vtkNew<vtkPolyData> empty;
  Config cfg;
  cfg.Lights = { PointLight(0.0, 0.0, 2.0, 1.0) };
  cfg.AOSamples = 8;
  Result r = RunFilter(empty, cfg);
  EXPECT_EQ(r.Output->GetNumberOfPoints(), 0);
  EXPECT_EQ(r.Output->GetNumberOfCells(), 0);
  EXPECT_EQ(r.Rays, 0);
  // Empty occluders are no occluders.
  auto plane = MakePlane(1.0, 10);
  vtkNew<vtkPolyData> noOccluders;
  cfg.Occluders = noOccluders;
  Result p = RunFilter(plane, cfg);
  ASSERT_TRUE(ArraysPresent(p, plane->GetNumberOfPoints(), 1));
  for (vtkIdType i = 0; i < plane->GetNumberOfPoints(); ++i)
  {
    EXPECT_EQ(p.Visibility->GetValue(i), 1.0f) << i;
  }
}

TEST(LightVisibility, SwitchedOffLight)
{
  auto plane = MakePlane(2.0, 40);
  SphereSpec sphere = MakeSphere(0.0, 0.0, 1.0, 0.5, 32, 16);
  vtkNew<vtkLightVisibility> f;
  f->SetInputData(plane);
  f->SetOccluderData(sphere.Mesh);
  auto a = MakeLight(PointLight(0.0, 0.0, 3.0, 2.0));
  auto b = MakeLight(DirectionalLight(0.6, 0.3, 2.0, 1.5));
  f->AddLight(a);
  f->AddLight(b);
  f->Update();
  const vtkIdType raysBoth = f->GetNumberOfRaysLastExecute();
  auto* eBoth = vtkFloatArray::SafeDownCast(f->GetOutput()->GetPointData()->GetArray("Irradiance"));
  ASSERT_NE(eBoth, nullptr);
  std::vector<float> both(eBoth->GetPointer(0), eBoth->GetPointer(0) + eBoth->GetNumberOfValues());

  b->SwitchOff();
  f->Update();
  const vtkIdType raysOne = f->GetNumberOfRaysLastExecute();
  auto* vis =
    vtkFloatArray::SafeDownCast(f->GetOutput()->GetPointData()->GetArray("LightVisibility"));
  ASSERT_NE(vis, nullptr);
  ASSERT_EQ(vis->GetNumberOfComponents(), 2) << "a switched-off light keeps its component";
  int nonzero = 0, firstLit = 0;
  for (vtkIdType i = 0; i < vis->GetNumberOfTuples(); ++i)
  {
    nonzero += vis->GetComponent(i, 1) != 0.0f;
    firstLit += vis->GetComponent(i, 0) == 1.0f;
  }
  EXPECT_EQ(nonzero, 0);
  EXPECT_GT(firstLit, 0);
  EXPECT_LT(raysOne, raysBoth);
  EXPECT_GT(raysOne, 0);
  // The off light adds nothing: the irradiance is the first light's alone, not more than both.
  auto* eOne = vtkFloatArray::SafeDownCast(f->GetOutput()->GetPointData()->GetArray("Irradiance"));
  ASSERT_NE(eOne, nullptr);
  int lessSomewhere = 0;
  for (vtkIdType i = 0; i < eOne->GetNumberOfTuples(); ++i)
  {
    EXPECT_LE(eOne->GetValue(i), both[i] * (1.0f + 1e-6f)) << i;
    lessSomewhere += eOne->GetValue(i) < both[i];
  }
  EXPECT_GT(lessSomewhere, 0);

  // The only light, off: no rays, zeros.
  vtkNew<vtkLightVisibility> g;
  g->SetInputData(plane);
  auto c = MakeLight(PointLight(0.0, 0.0, 3.0, 2.0));
  c->SwitchOff();
  g->AddLight(c);
  g->Update();
  EXPECT_EQ(g->GetNumberOfRaysLastExecute(), 0);
  auto* e = vtkFloatArray::SafeDownCast(g->GetOutput()->GetPointData()->GetArray("Irradiance"));
  auto* v =
    vtkFloatArray::SafeDownCast(g->GetOutput()->GetPointData()->GetArray("LightVisibility"));
  if (e && v)
  {
    for (vtkIdType i = 0; i < e->GetNumberOfTuples(); ++i)
    {
      EXPECT_EQ(e->GetValue(i), 0.0f) << i;
      EXPECT_EQ(v->GetValue(i), 0.0f) << i;
    }
  }
  std::printf("[switched off] only light off: arrays %s\n", e && v ? "present" : "absent");
  std::printf("[switched off] rays: both on %lld, one off %lld, only light off %lld\n",
    static_cast<long long>(raysBoth), static_cast<long long>(raysOne),
    static_cast<long long>(g->GetNumberOfRaysLastExecute()));
}

TEST(LightVisibility, RejectedParametersKeepTheirValue)
{
  vtkNew<vtkLightVisibility> f;
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(f);
  f->SetAmbientOcclusionSamples(8);
  f->SetAmbientOcclusionDistance(2.5);
  f->SetMinimumDistance(1e-3);
  ASSERT_EQ(catcher->Errors.size(), 0u);

  f->SetAmbientOcclusionSamples(-1);
  EXPECT_EQ(catcher->Errors.size(), 1u);
  EXPECT_EQ(f->GetAmbientOcclusionSamples(), 8);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  f->SetAmbientOcclusionDistance(nan);
  EXPECT_EQ(catcher->Errors.size(), 2u);
  EXPECT_EQ(f->GetAmbientOcclusionDistance(), 2.5);
  f->SetAmbientOcclusionDistance(inf);
  EXPECT_EQ(catcher->Errors.size(), 3u);
  EXPECT_EQ(f->GetAmbientOcclusionDistance(), 2.5);

  size_t errors = catcher->Errors.size();
  for (double bad : { 0.0, -1.0, nan, inf })
  {
    f->SetMinimumDistance(bad);
    EXPECT_EQ(catcher->Errors.size(), ++errors) << bad;
    EXPECT_EQ(f->GetMinimumDistance(), 1e-3) << bad;
  }

  // Valid: a non-positive distance selects the default length; zero samples turn AO off.
  f->SetAmbientOcclusionDistance(-1.0);
  EXPECT_EQ(f->GetAmbientOcclusionDistance(), -1.0);
  f->SetAmbientOcclusionSamples(0);
  EXPECT_EQ(f->GetAmbientOcclusionSamples(), 0);
  EXPECT_EQ(catcher->Errors.size(), errors);
}

// 8. Without port 1 the receivers occlude themselves.
TEST(LightVisibility, SelfShadowingSphereAlone)
{
  SphereSpec sphere = MakeSphere(0.0, 0.0, 0.0, 1.0, 64, 32);
  ASSERT_NE(sphere.Mesh->GetPointData()->GetNormals(), nullptr);
  Config cfg;
  cfg.Lights = { DirectionalLight(0.0, 0.0, 1.0, 2.0) };
  Result r = RunFilter(sphere.Mesh, cfg);
  EXPECT_EQ(r.Errors, 0);
  ASSERT_TRUE(ArraysPresent(r, sphere.Mesh->GetNumberOfPoints(), 1));
  int away = 0, front = 0;
  double worst = 0.0;
  for (vtkIdType i = 0; i < sphere.Mesh->GetNumberOfPoints(); ++i)
  {
    double p[3], n[3];
    SamplePosition(sphere.Mesh, false, i, p, n);
    if (n[2] < -1e-6)
    {
      ++away;
      EXPECT_EQ(r.Visibility->GetValue(i), 0.0f) << i;
      EXPECT_EQ(r.Irradiance->GetValue(i), 0.0f) << i;
    }
    else if (n[2] > 0.2) // clear of the terminator: a convex body does not shadow its front
    {
      ++front;
      EXPECT_EQ(r.Visibility->GetValue(i), 1.0f) << i;
      const double rel = std::fabs(r.Irradiance->GetValue(i) - 2.0 * n[2]) / (2.0 * n[2]);
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 1e-4) << i;
    }
  }
  std::printf(
    "[sphere alone] facing away %d (all 0), front %d (all 1, worst rel %.3g), rays %lld\n", away,
    front, worst, static_cast<long long>(r.Rays));
  EXPECT_GT(away, 500);
  EXPECT_GT(front, 500);
  EXPECT_GT(r.Rays, 0);
}

TEST(LightVisibility, SelfShadowingPlaneAndSphereAsOneInput)
{
  auto plane = MakePlane(2.0, 120);
  SphereSpec sphere = MakeSphere(0.0, 0.0, 1.0, 0.5);
  vtkNew<vtkAppendPolyData> app;
  app->AddInputData(plane);
  app->AddInputData(sphere.Mesh);
  app->Update();
  vtkPolyData* both = app->GetOutput();
  Config cfg;
  cfg.Lights = { DirectionalLight(0.6, 0.3, 2.0, 1.5) };
  Result r = RunFilter(both, cfg);
  EXPECT_EQ(r.Errors, 0);
  ASSERT_TRUE(ArraysPresent(r, both->GetNumberOfPoints(), 1));
  // The plane's points come first; their normals are +z either way (given or area-weighted).
  Agreement a = Compare(both, r, cfg, &sphere, 0, plane->GetNumberOfPoints());
  Report("one input, no port 1", a);
  EXPECT_EQ(a.Mismatch[0], 0);
  EXPECT_GT(a.Dark[0], 500);
  EXPECT_GT(a.Lit[0], 5000);
  EXPECT_EQ(a.IrradianceBad, 0) << "worst relative error " << a.WorstRel;
}
