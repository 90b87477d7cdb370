// SPDX-License-Identifier: BSD-3-Clause
// vtkVertexNormals on hard cases: degenerate and sliver faces, cancellation, huge and tiny
// coordinates, non-manifold edges, mixed winding, and bad input.
#include "vtkShadingAnalyticMeshes.h"
#include "vtkShadingTestUtilities.h"
#include "vtkVertexNormals.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <gtest/gtest.h>

#include <limits>

using namespace vtkShadingTest;
using namespace vtkShadingExamples;

namespace
{
const int kWeightings[] = { vtkVertexNormals::UNIFORM, vtkVertexNormals::AREA,
  vtkVertexNormals::ANGLE, vtkVertexNormals::MAX };
const char* Name(int w)
{
  return vtkVertexNormals::GetWeightingAsString(w);
}

struct Result
{
  vtkSmartPointer<vtkPolyData> Out;
  vtkIdType Fallbacks = 0;
  vtkIdType Degenerate = 0;
  std::vector<std::string> Errors;
};

Result RunFilter(vtkPolyData* in, int w)
{
  vtkNew<vtkVertexNormals> f;
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(f);
  f->SetInputData(in);
  f->SetWeighting(w);
  f->Update();
  Result r;
  r.Out = vtkSmartPointer<vtkPolyData>::New();
  r.Out->ShallowCopy(f->GetOutput());
  r.Fallbacks = f->GetNumberOfFallbackNormals();
  r.Degenerate = f->GetNumberOfDegenerateCells();
  r.Errors = catcher->Errors;
  return r;
}

std::vector<double> NormalOf(const Result& r, vtkIdType i)
{
  double n[3];
  r.Out->GetPointData()->GetNormals()->GetTuple(i, n);
  return { n[0], n[1], n[2] };
}

// A small fan around point 0 (a pyramid apex) used as the base of several cases.
std::vector<std::vector<double>> FanPoints()
{
  return { { 0, 0, 0.3 }, { 1, 0, 0 }, { 0.3, 1, 0 }, { -1, 0.2, 0 }, { -0.2, -1, 0 } };
}
std::vector<std::vector<vtkIdType>> FanCells()
{
  return { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 3, 4 }, { 0, 4, 1 } };
}

void ExpectEqualNormals(const Result& a, const Result& b, vtkIdType n, const char* what)
{
  for (vtkIdType i = 0; i < n; ++i)
  {
    EXPECT_EQ(NormalOf(a, i), NormalOf(b, i)) << what << " point " << i;
  }
}
}

TEST(HardCases, ZeroAreaTrianglesAddNothing)
{
  auto pts = FanPoints();
  pts.push_back({ 2, 0, 0 }); // 5: collinear with 1 and 0's projection line
  auto cells = FanCells();
  auto base = MakeMesh(pts, cells);
  auto withDegenerate = cells;
  withDegenerate.push_back({ 1, 5, 1 }); // repeated index
  withDegenerate.push_back({ 0, 0, 2 }); // repeated index at the apex
  pts.push_back({ 3, 0, 0 });            // 6
  withDegenerate.push_back({ 1, 5, 6 }); // collinear, distinct points
  auto mesh = MakeMesh(pts, withDegenerate);
  auto baseWide = MakeMesh(pts, cells);
  for (int w : kWeightings)
  {
    const Result a = RunFilter(baseWide, w), b = RunFilter(mesh, w);
    ExpectEqualNormals(a, b, 5, Name(w));
    EXPECT_EQ(b.Degenerate, 3) << Name(w);
    EXPECT_TRUE(AllFinite(b.Out->GetPointData()->GetNormals()));
    // Points 5 and 6 are touched only by degenerate faces: the fallback, counted.
    EXPECT_EQ(NormalOf(b, 5), (std::vector<double>{ 0, 0, 1 })) << Name(w);
    EXPECT_EQ(NormalOf(b, 6), (std::vector<double>{ 0, 0, 1 })) << Name(w);
    EXPECT_EQ(b.Fallbacks, 2) << Name(w);
  }
}

TEST(HardCases, UnreferencedPointsGetTheDocumentedFallback)
{
  auto pts = FanPoints();
  pts.push_back({ 5, 5, 5 });
  auto mesh = MakeMesh(pts, FanCells());
  vtkNew<vtkVertexNormals> f;
  f->SetInputData(mesh);
  f->SetFallbackNormal(0, 3, 4); // normalised to (0, 0.6, 0.8)
  f->Update();
  double n[3];
  f->GetOutput()->GetPointData()->GetNormals()->GetTuple(5, n);
  EXPECT_FLOAT_EQ(n[0], 0.0f);
  EXPECT_FLOAT_EQ(n[1], 0.6f);
  EXPECT_FLOAT_EQ(n[2], 0.8f);
  EXPECT_EQ(f->GetNumberOfFallbackNormals(), 1);
  // A nonsense fallback is rejected and the previous one kept.
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(f);
  f->SetFallbackNormal(0, 0, 0);
  f->SetFallbackNormal(std::numeric_limits<double>::quiet_NaN(), 0, 1);
  EXPECT_EQ(catcher->Errors.size(), 2u);
  EXPECT_DOUBLE_EQ(f->GetFallbackNormal()[1], 0.6);
}

TEST(HardCases, FacesThatCancelExactly)
{
  // The same triangle twice with opposite winding: every vertex sum is exactly zero.
  auto mesh =
    MakeMesh({ { 0, 0, 0 }, { 1, 0.1, 0.2 }, { 0.2, 1, 0.3 } }, { { 0, 1, 2 }, { 0, 2, 1 } });
  for (int w : kWeightings)
  {
    const Result r = RunFilter(mesh, w);
    EXPECT_EQ(r.Fallbacks, 3) << Name(w);
    for (vtkIdType i = 0; i < 3; ++i)
    {
      EXPECT_EQ(NormalOf(r, i), (std::vector<double>{ 0, 0, 1 })) << Name(w);
    }
  }
}

TEST(HardCases, NeedleAndCapSlivers)
{
  // A fan where one face is a needle (angle 1e-7 rad at the apex) and one is a cap (angle near
  // pi): all normals stay unit, finite, and the planar fan keeps the plane's normal exactly.
  const double e = 1e-7;
  auto mesh =
    MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, e, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 0.5, -e, 0 } },
      { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 3, 4 }, { 0, 5, 1 } });
  // Rotate into a general plane with a double-precision transform.
  vtkNew<vtkTransform> t;
  t->RotateWXYZ(37.0, 0.3, -0.8, 0.5);
  vtkNew<vtkTransformPolyDataFilter> tf;
  tf->SetTransform(t);
  tf->SetInputData(mesh);
  tf->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  tf->Update();
  double expected[3];
  const double up[3] = { 0.0, 0.0, 1.0 };
  t->TransformNormal(up, expected);
  for (int w : kWeightings)
  {
    const Result r = RunFilter(tf->GetOutput(), w);
    EXPECT_EQ(r.Fallbacks, 0) << Name(w);
    for (vtkIdType i = 0; i < 6; ++i)
    {
      const std::vector<double> n = NormalOf(r, i);
      EXPECT_LT(Angle(n.data(), expected), 1e-6) << Name(w) << " point " << i;
    }
  }
}

TEST(HardCases, TranslationAndScaleInvariance)
{
  AnalyticMesh m = Torus(30, 15, 0.2);
  auto doubles = [](vtkPolyData* in, double s, double offset)
  {
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(in->GetNumberOfPoints());
    for (vtkIdType i = 0; i < in->GetNumberOfPoints(); ++i)
    {
      double p[3];
      in->GetPoint(i, p);
      pts->SetPoint(i, p[0] * s + offset, p[1] * s - offset, p[2] * s + 0.5 * offset);
    }
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(pts);
    out->SetPolys(in->GetPolys());
    return out;
  };
  for (int w : kWeightings)
  {
    const Result ref = RunFilter(doubles(m.Mesh, 1.0, 0.0), w);
    for (auto sc : { std::make_pair(1.0, 1e6), std::make_pair(1e-8, 0.0), std::make_pair(1e8, 0.0),
           std::make_pair(1e-8, 1e-2) })
    {
      const Result r = RunFilter(doubles(m.Mesh, sc.first, sc.second), w);
      EXPECT_EQ(r.Fallbacks, 0);
      EXPECT_LT(
        MaxAngle(ref.Out->GetPointData()->GetNormals(), r.Out->GetPointData()->GetNormals()), 2e-6)
        << Name(w) << " scale " << sc.first << " offset " << sc.second;
    }
    // Float points scaled (not translated: float cannot hold 1e6 offsets) also agree.
    vtkNew<vtkPoints> fp;
    fp->SetDataTypeToFloat();
    for (vtkIdType i = 0; i < m.Mesh->GetNumberOfPoints(); ++i)
    {
      double p[3];
      m.Mesh->GetPoint(i, p);
      fp->InsertNextPoint(p[0] * 1e-8, p[1] * 1e-8, p[2] * 1e-8);
    }
    vtkNew<vtkPolyData> tiny;
    tiny->SetPoints(fp);
    tiny->SetPolys(m.Mesh->GetPolys());
    const Result r = RunFilter(tiny, w);
    EXPECT_LT(
      MaxAngle(ref.Out->GetPointData()->GetNormals(), r.Out->GetPointData()->GetNormals()), 1e-4)
      << Name(w);
  }
}

TEST(HardCases, NonManifoldEdgeAndMixedWinding)
{
  // Three faces on the edge (0,1); the third is wound the other way. The result must equal the
  // weighted sum computed by hand (the filter does not reorient).
  const std::vector<std::vector<double>> p = { { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 1, 0 },
    { 0.5, -1, 0.2 }, { 0.5, 0.1, 1 } };
  auto mesh = MakeMesh(p, { { 0, 1, 2 }, { 1, 0, 3 }, { 1, 0, 4 } });
  const Result r = RunFilter(mesh, vtkVertexNormals::AREA);
  EXPECT_EQ(r.Fallbacks, 0);
  auto area = [&](int a, int b, int c)
  {
    const double u[3] = { p[b][0] - p[a][0], p[b][1] - p[a][1], p[b][2] - p[a][2] };
    const double v[3] = { p[c][0] - p[a][0], p[c][1] - p[a][1], p[c][2] - p[a][2] };
    return std::vector<double>{ u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
  };
  const auto a1 = area(0, 1, 2), a2 = area(1, 0, 3), a3 = area(1, 0, 4);
  double s[3] = { a1[0] + a2[0] + a3[0], a1[1] + a2[1] + a3[1], a1[2] + a2[2] + a3[2] };
  const std::vector<double> n0 = NormalOf(r, 0);
  EXPECT_LT(Angle(n0.data(), s), 1e-6);
  for (int w : kWeightings)
  {
    EXPECT_TRUE(AllFinite(RunFilter(mesh, w).Out->GetPointData()->GetNormals())) << Name(w);
  }
}

TEST(HardCases, BadInputGivesAnErrorAndAnEmptyOutput)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case
  {
    const char* What;
    vtkSmartPointer<vtkPolyData> Mesh;
    const char* Message;
  };
  std::vector<Case> cases;
  cases.push_back({ "NaN point",
    MakeMesh({ { 0, 0, 0 }, { 1, 0, nan }, { 0, 1, 0 } }, { { 0, 1, 2 } }), "non-finite" });
  cases.push_back({ "Inf point (float)",
    MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, inf, 0 } }, { { 0, 1, 2 } }, VTK_FLOAT),
    "non-finite" });
  cases.push_back({ "id out of range",
    MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 3 } }), "outside" });
  cases.push_back({ "negative id",
    MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, -1, 2 } }), "outside" });
  cases.push_back({ "no cells", MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 } }, {}), "no polygons" });
  cases.push_back({ "no points", vtkSmartPointer<vtkPolyData>::New(), "no points" });
  for (int w : kWeightings)
  {
    for (const Case& c : cases)
    {
      const Result r = RunFilter(c.Mesh, w);
      ASSERT_EQ(r.Errors.size(), 1u) << c.What;
      EXPECT_NE(r.Errors[0].find(c.Message), std::string::npos) << c.What << ": " << r.Errors[0];
      EXPECT_EQ(r.Out->GetNumberOfPoints(), 0) << c.What;
      EXPECT_EQ(r.Out->GetNumberOfCells(), 0) << c.What;
    }
  }
  // A strip with an out-of-range id is caught as well.
  auto strip = MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } }, {});
  vtkNew<vtkCellArray> strips;
  const vtkIdType s[5] = { 0, 1, 2, 3, 9 };
  strips->InsertNextCell(5, s);
  strip->SetStrips(strips);
  const Result r = RunFilter(strip, vtkVertexNormals::AREA);
  EXPECT_EQ(r.Errors.size(), 1u);
  EXPECT_EQ(r.Out->GetNumberOfPoints(), 0);
}

TEST(HardCases, PolygonsWithFewerThanThreePointsAreDegenerate)
{
  auto pts = FanPoints();
  auto cells = FanCells();
  cells.push_back({ 1, 2 });
  cells.push_back({ 3, 1, 2, 3 }); // repeated point in a quad: still a usable triangle
  auto mesh = MakeMesh(pts, cells);
  for (int w : kWeightings)
  {
    const Result r = RunFilter(mesh, w);
    EXPECT_TRUE(r.Errors.empty());
    EXPECT_EQ(r.Degenerate, 1) << Name(w);
    EXPECT_TRUE(AllFinite(r.Out->GetPointData()->GetNormals()));
  }
}
