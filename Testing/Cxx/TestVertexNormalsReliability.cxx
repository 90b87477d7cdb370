// SPDX-License-Identifier: BSD-3-Clause
// vtkVertexNormals under the fault classes the fuzzers found (issue 16), one test per class:
// - stale normals: connectivity or offsets edited in place, then Modified() on the edited array
//   (VTK 9.1 leaves the vtkCellArray's MTime alone) or on the poly data only;
// - the SIGSEGV in the SSE triangle kernel: an id edited in place to far out of range, with the
//   stale topology reused (corpus seed edit-to-out-of-range);
// - vertex and line cells with ids out of range or negative passed through unchecked (seeds
//   line-id-out-of-range, vert-negative-id);
// - cell arrays whose offsets do not start at 0, decrease or overrun the connectivity (seed
//   raw-offsets).
#include "vtkShadingAnalyticMeshes.h"
#include "vtkShadingTestUtilities.h"
#include "vtkVertexNormals.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

#include <gtest/gtest.h>

#include <limits>

using namespace vtkShadingTest;
using namespace vtkShadingExamples;

namespace
{
const int kWeightings[] = { vtkVertexNormals::UNIFORM, vtkVertexNormals::AREA,
  vtkVertexNormals::ANGLE, vtkVertexNormals::MAX };

// The normals a fresh filter gives (no cache).
vtkSmartPointer<vtkDataArray> FreshNormals(vtkPolyData* mesh, int w)
{
  vtkNew<vtkVertexNormals> f;
  f->SetWeighting(w);
  f->SetInputData(mesh);
  f->Update();
  return f->GetOutput()->GetPointData()->GetNormals();
}

// Swaps two ids of every polygon in [first, last) in place: the faces turn over.
void FlipPolys(vtkPolyData* mesh, vtkIdType first, vtkIdType last)
{
  vtkDataArray* conn = mesh->GetPolys()->GetConnectivityArray();
  for (vtkIdType c = first; c < last; ++c)
  {
    const double a = conn->GetComponent(3 * c + 1, 0);
    conn->SetComponent(3 * c + 1, 0, conn->GetComponent(3 * c + 2, 0));
    conn->SetComponent(3 * c + 2, 0, a);
  }
}

// A sphere (big enough for the parallel path) with 32- or 64-bit cell storage.
vtkSmartPointer<vtkPolyData> SphereMesh(bool ids64)
{
  AnalyticMesh m = Sphere(120, 60);
  if (!ids64)
  {
    m.Mesh->GetPolys()->ConvertTo32BitStorage();
  }
  return m.Mesh;
}

struct RunResult
{
  vtkSmartPointer<vtkPolyData> Out;
  std::vector<std::string> Errors;
};

RunResult RunCaught(vtkVertexNormals* f)
{
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(f);
  f->Modified();
  f->Update();
  return { f->GetOutput(), catcher->Errors };
}
}

TEST(Reliability, ConnectivityEditedInPlaceIsNotStale)
{
  for (bool ids64 : { false, true })
  {
    for (int w : kWeightings)
    {
      auto mesh = SphereMesh(ids64);
      vtkNew<vtkVertexNormals> f;
      f->SetWeighting(w);
      f->SetInputData(mesh);
      f->Update();
      ASSERT_EQ(f->GetNumberOfTopologyBuilds(), 1);
      // Only the connectivity array is told: vtkCellArray::GetMTime() does not change.
      const vtkMTimeType cellsTime = mesh->GetPolys()->GetMTime();
      FlipPolys(mesh, 0, 500);
      mesh->GetPolys()->GetConnectivityArray()->Modified();
      EXPECT_EQ(mesh->GetPolys()->GetMTime(), cellsTime) << "VTK changed: the test needs a look";
      f->Modified(); // the pipeline does not see the array either: force the execution
      f->Update();
      EXPECT_EQ(f->GetNumberOfTopologyBuilds(), 2);
      EXPECT_TRUE(BitwiseEqual(f->GetOutput()->GetPointData()->GetNormals(), FreshNormals(mesh, w)))
        << vtkVertexNormals::GetWeightingAsString(w) << (ids64 ? " 64" : " 32");
      // Only the poly data is told.
      FlipPolys(mesh, 1000, 1400);
      mesh->Modified();
      f->Update();
      EXPECT_EQ(f->GetNumberOfTopologyBuilds(), 3);
      EXPECT_TRUE(
        BitwiseEqual(f->GetOutput()->GetPointData()->GetNormals(), FreshNormals(mesh, w)));
      // Moving points alone keeps the analysis.
      mesh->GetPoints()->SetPoint(7, 0.1, 0.2, 0.9);
      mesh->GetPoints()->Modified();
      f->Update();
      EXPECT_EQ(f->GetNumberOfTopologyBuilds(), 3);
      EXPECT_TRUE(
        BitwiseEqual(f->GetOutput()->GetPointData()->GetNormals(), FreshNormals(mesh, w)));
    }
  }
}

TEST(Reliability, OffsetsEditedInPlaceAreSeen)
{
  // Two triangles sharing an edge, stored as one quad's worth of ids plus a triangle; moving an
  // offset in place turns the cells into a quad and a degenerate pair.
  auto mesh = MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0.5 }, { 0, 1, 0 } },
    { { 0, 1, 2 }, { 0, 2, 3 }, { 1, 3, 2 } });
  vtkNew<vtkVertexNormals> f;
  f->SetInputData(mesh);
  f->Update();
  const vtkIdType degenerateBefore = f->GetNumberOfDegenerateCells();
  vtkDataArray* off = mesh->GetPolys()->GetOffsetsArray();
  off->SetComponent(1, 0, 4); // cells: (0 1 2 0), (2 3), (1 3 2)
  off->Modified();
  f->Modified(); // the pipeline does not see the array: force the execution
  f->Update();
  EXPECT_EQ(f->GetNumberOfTopologyBuilds(), 2);
  EXPECT_EQ(degenerateBefore, 0);
  EXPECT_EQ(f->GetNumberOfDegenerateCells(), 1); // the two-point cell
  EXPECT_TRUE(BitwiseEqual(
    f->GetOutput()->GetPointData()->GetNormals(), FreshNormals(mesh, vtkVertexNormals::AREA)));
}

TEST(Reliability, IdEditedInPlaceFarOutOfRangeIsAnError)
{
  // The fuzzer's SIGSEGV: the cached chunks said "ids checked, loads safe" while an id had been
  // edited to 2^31 - 1; the SSE kernel then loaded a point 24 GB past the array.
  for (bool ids64 : { false, true })
  {
    for (int w : kWeightings)
    {
      auto mesh = SphereMesh(ids64);
      vtkNew<vtkVertexNormals> f;
      f->SetWeighting(w);
      f->SetInputData(mesh);
      f->Update();
      vtkDataArray* conn = mesh->GetPolys()->GetConnectivityArray();
      const double saved = conn->GetComponent(3001, 0);
      conn->SetComponent(3001, 0, std::numeric_limits<vtkTypeInt32>::max());
      conn->Modified();
      const RunResult bad = RunCaught(f);
      ASSERT_EQ(bad.Errors.size(), 1u);
      EXPECT_NE(bad.Errors[0].find("outside"), std::string::npos);
      EXPECT_EQ(bad.Out->GetNumberOfPoints(), 0);
      EXPECT_EQ(bad.Out->GetNumberOfCells(), 0);
      // Repaired in place: normals again, equal to a fresh filter's.
      conn->SetComponent(3001, 0, saved);
      conn->Modified();
      const RunResult good = RunCaught(f);
      EXPECT_TRUE(good.Errors.empty());
      EXPECT_TRUE(BitwiseEqual(good.Out->GetPointData()->GetNormals(), FreshNormals(mesh, w)));
    }
  }
}

TEST(Reliability, VertexAndLineIdsAreChecked)
{
  const vtkIdType cases[][2] = { { 0, 5 }, { 0, -1 }, { 4, std::numeric_limits<vtkIdType>::max() },
    { -7, 1 } };
  for (const auto& ids : cases)
  {
    for (bool asLine : { false, true })
    {
      auto mesh = MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 1 } },
        { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } });
      vtkNew<vtkCellArray> cells;
      cells->InsertNextCell(2, ids); // a line, or a poly-vertex of two points
      if (asLine)
      {
        mesh->SetLines(cells);
      }
      else
      {
        mesh->SetVerts(cells);
      }
      vtkNew<vtkVertexNormals> f;
      f->SetInputData(mesh);
      const RunResult r = RunCaught(f);
      ASSERT_EQ(r.Errors.size(), 1u) << ids[0] << " " << ids[1] << (asLine ? " line" : " vert");
      EXPECT_NE(r.Errors[0].find("outside"), std::string::npos) << r.Errors[0];
      EXPECT_EQ(r.Out->GetNumberOfCells(), 0);
      EXPECT_EQ(r.Out->GetNumberOfPoints(), 0);
    }
  }
  // In range they pass through (the documented behaviour), with their ids intact.
  auto mesh = MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 } });
  vtkNew<vtkCellArray> lines;
  const vtkIdType l[2] = { 2, 0 };
  lines->InsertNextCell(2, l);
  mesh->SetLines(lines);
  vtkNew<vtkVertexNormals> f;
  f->SetInputData(mesh);
  const RunResult r = RunCaught(f);
  EXPECT_TRUE(r.Errors.empty());
  ASSERT_EQ(r.Out->GetNumberOfLines(), 1);
  vtkIdType npts;
  const vtkIdType* pts;
  r.Out->GetLines()->GetCellAtId(0, npts, pts);
  ASSERT_EQ(npts, 2);
  EXPECT_EQ(pts[0], 2);
  EXPECT_EQ(pts[1], 0);
}

TEST(Reliability, InconsistentOffsetsAreAnError)
{
  struct Case
  {
    const char* What;
    std::vector<vtkTypeInt64> Offsets;
    int Which; // 0 verts, 1 lines, 2 polys, 3 strips
  };
  const std::vector<Case> cases = { { "polys decreasing", { 0, 6, 3, 9 }, 2 },
    { "polys first offset not 0", { 3, 6, 9 }, 2 }, { "polys past the end", { 0, 3, 6, 12 }, 2 },
    { "polys short of the end", { 0, 3, 6 }, 2 }, { "polys negative", { 0, -3, 9 }, 2 },
    { "polys no offsets", {}, 2 }, { "strips decreasing", { 0, 5, 4, 9 }, 3 },
    { "lines past the end", { 0, 2, 40 }, 1 }, { "verts decreasing", { 0, 4, 2, 9 }, 0 } };
  for (const Case& c : cases)
  {
    for (bool ids64 : { false, true })
    {
      auto mesh = MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
        { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 } });
      vtkSmartPointer<vtkDataArray> off, conn;
      if (ids64)
      {
        off = vtkSmartPointer<vtkTypeInt64Array>::New();
        conn = vtkSmartPointer<vtkTypeInt64Array>::New();
      }
      else
      {
        off = vtkSmartPointer<vtkTypeInt32Array>::New();
        conn = vtkSmartPointer<vtkTypeInt32Array>::New();
      }
      for (vtkTypeInt64 o : c.Offsets)
      {
        off->InsertNextTuple1(static_cast<double>(o));
      }
      for (int i = 0; i < 9; ++i)
      {
        conn->InsertNextTuple1(i % 4);
      }
      vtkNew<vtkCellArray> cells;
      ASSERT_TRUE(cells->SetData(off, conn)) << c.What;
      if (c.Which == 0)
      {
        mesh->SetVerts(cells);
      }
      else if (c.Which == 1)
      {
        mesh->SetLines(cells);
      }
      else if (c.Which == 2)
      {
        mesh->SetPolys(cells);
      }
      else
      {
        mesh->SetStrips(cells);
      }
      vtkNew<vtkVertexNormals> f;
      f->SetInputData(mesh);
      f->ComputeCellNormalsOn();
      const RunResult r = RunCaught(f);
      ASSERT_EQ(r.Errors.size(), 1u) << c.What;
      EXPECT_EQ(r.Out->GetNumberOfPoints(), 0) << c.What;
      EXPECT_EQ(r.Out->GetNumberOfCells(), 0) << c.What;
    }
  }
}
