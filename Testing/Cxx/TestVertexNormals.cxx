// SPDX-License-Identifier: BSD-3-Clause
// vtkVertexNormals: API, accuracy against analytic normals, cell types, determinism, caching.
#include "vtkShadingAnalyticMeshes.h"
#include "vtkShadingTestUtilities.h"
#include "vtkVertexNormals.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStripper.h"
#include "vtkTriangleMeshPointNormals.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <numeric>
#include <sstream>
#include <string>

using namespace vtkShadingTest;
using namespace vtkShadingExamples;

namespace
{
const int kWeightings[] = { vtkVertexNormals::UNIFORM, vtkVertexNormals::AREA,
  vtkVertexNormals::ANGLE, vtkVertexNormals::MAX };

vtkSmartPointer<vtkPolyData> RunFilter(vtkPolyData* in, int weighting, bool cellNormals = false)
{
  vtkNew<vtkVertexNormals> f;
  f->SetInputData(in);
  f->SetWeighting(weighting);
  f->SetComputeCellNormals(cellNormals);
  f->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}
}

TEST(VertexNormals, DefaultsAndPrintSelf)
{
  vtkNew<vtkVertexNormals> f;
  EXPECT_EQ(f->GetWeighting(), vtkVertexNormals::AREA);
  EXPECT_STREQ(f->GetWeightingAsString(), "Area");
  EXPECT_FALSE(f->GetComputeCellNormals());
  f->SetWeightingToMax();
  EXPECT_STREQ(f->GetWeightingAsString(), "Max");
  f->SetWeighting(17); // clamped
  EXPECT_EQ(f->GetWeighting(), vtkVertexNormals::MAX);
  std::ostringstream os;
  f->Print(os);
  EXPECT_NE(os.str().find("Weighting: Max"), std::string::npos);
}

TEST(VertexNormals, OutputIsActiveUnitFloatNormalsAndPassesDataThrough)
{
  AnalyticMesh m = Sphere(24, 13);
  vtkNew<vtkIntArray> tag;
  tag->SetName("Tag");
  tag->SetNumberOfTuples(m.Mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < tag->GetNumberOfTuples(); ++i)
  {
    tag->SetValue(i, static_cast<int>(i * 3));
  }
  m.Mesh->GetPointData()->AddArray(tag);
  const vtkMTimeType before = m.Mesh->GetMTime();
  for (int w : kWeightings)
  {
    auto out = RunFilter(m.Mesh, w);
    vtkDataArray* n = out->GetPointData()->GetNormals();
    ASSERT_NE(n, nullptr);
    EXPECT_STREQ(n->GetName(), "Normals");
    EXPECT_TRUE(vtkFloatArray::SafeDownCast(n) != nullptr);
    EXPECT_EQ(n->GetNumberOfTuples(), m.Mesh->GetNumberOfPoints());
    for (vtkIdType i = 0; i < n->GetNumberOfTuples(); ++i)
    {
      double v[3];
      n->GetTuple(i, v);
      EXPECT_NEAR(v[0] * v[0] + v[1] * v[1] + v[2] * v[2], 1.0, 1e-6);
    }
    EXPECT_EQ(out->GetPointData()->GetArray("Tag"), tag.GetPointer());
    EXPECT_EQ(out->GetPolys()->GetNumberOfCells(), m.Mesh->GetPolys()->GetNumberOfCells());
    EXPECT_EQ(out->GetPoints()->GetData(), m.Mesh->GetPoints()->GetData());
  }
  EXPECT_EQ(m.Mesh->GetMTime(), before);
  EXPECT_EQ(m.Mesh->GetPointData()->GetNormals(), nullptr); // input untouched
}

TEST(VertexNormals, MaxIsExactOnSpheresAndOthersConverge)
{
  for (double jitter : { 0.0, 0.2 })
  {
    AnalyticMesh coarse = Sphere(16, 10, jitter), fine = Sphere(64, 34, jitter);
    for (int w : kWeightings)
    {
      const AngularError ec =
        CompareNormals(RunFilter(coarse.Mesh, w)->GetPointData()->GetNormals(), coarse.Normals);
      const AngularError ef =
        CompareNormals(RunFilter(fine.Mesh, w)->GetPointData()->GetNormals(), fine.Normals);
      EXPECT_EQ(ec.Invalid + ef.Invalid, 0);
      if (w == vtkVertexNormals::MAX)
      {
        // Max's weights are exact for points on a sphere: only float rounding remains.
        EXPECT_LT(ec.Max, 1e-3) << "jitter " << jitter;
        EXPECT_LT(ef.Max, 1e-3) << "jitter " << jitter;
      }
      else if (jitter > 0.0)
      {
        EXPECT_LT(ef.Mean, ec.Mean) << vtkVertexNormals::GetWeightingAsString(w);
        EXPECT_GT(ec.Mean, 1e-2) << vtkVertexNormals::GetWeightingAsString(w);
      }
    }
  }
}

TEST(VertexNormals, ErrorFallsWithTessellationOnTorusAndEllipsoid)
{
  for (int w : kWeightings)
  {
    double previous = 1e9;
    for (int res : { 12, 24, 48, 96 })
    {
      AnalyticMesh t = Torus(res, res / 2, 0.2);
      AnalyticMesh e = Ellipsoid(res, res / 2 + 1, 0.2);
      const double err =
        CompareNormals(RunFilter(t.Mesh, w)->GetPointData()->GetNormals(), t.Normals).Mean +
        CompareNormals(RunFilter(e.Mesh, w)->GetPointData()->GetNormals(), e.Normals).Mean;
      EXPECT_LT(err, previous) << vtkVertexNormals::GetWeightingAsString(w) << " res " << res;
      previous = err;
    }
    EXPECT_LT(previous, 2.5);
  }
}

TEST(VertexNormals, AreaMatchesVtkTriangleMeshPointNormals)
{
  AnalyticMesh m = Torus(40, 20, 0.2);
  vtkNew<vtkTriangleMeshPointNormals> ref;
  ref->SetInputData(m.Mesh);
  ref->Update();
  auto out = RunFilter(m.Mesh, vtkVertexNormals::AREA);
  EXPECT_LT(
    MaxAngle(out->GetPointData()->GetNormals(), ref->GetOutput()->GetPointData()->GetNormals()),
    1e-5);
}

TEST(VertexNormals, BitwiseIdenticalForAnyThreadCountAndPointOrder)
{
  AnalyticMesh m = Sphere(300, 152, 0.2); // ~90k points: many blocks
  std::vector<vtkIdType> perm;
  auto permuted = PermutePoints(m.Mesh, &perm);
  for (int w : kWeightings)
  {
    vtkSMPTools::Initialize(1);
    auto ref = RunFilter(m.Mesh, w);
    auto refPerm = RunFilter(permuted, w);
    for (int threads : { 2, 3, 8 })
    {
      vtkSMPTools::Initialize(threads);
      EXPECT_TRUE(BitwiseEqual(
        ref->GetPointData()->GetNormals(), RunFilter(m.Mesh, w)->GetPointData()->GetNormals()))
        << vtkVertexNormals::GetWeightingAsString(w) << " threads " << threads;
      EXPECT_TRUE(BitwiseEqual(refPerm->GetPointData()->GetNormals(),
        RunFilter(permuted, w)->GetPointData()->GetNormals()))
        << "permuted " << vtkVertexNormals::GetWeightingAsString(w) << " threads " << threads;
    }
    // Renumbering points does not change the order of the sums: same bits after un-permuting.
    vtkDataArray* a = ref->GetPointData()->GetNormals();
    vtkDataArray* b = refPerm->GetPointData()->GetNormals();
    vtkIdType mismatches = 0;
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        mismatches += a->GetComponent(i, k) != b->GetComponent(perm[i], k) ? 1 : 0;
      }
    }
    EXPECT_EQ(mismatches, 0) << vtkVertexNormals::GetWeightingAsString(w);
  }
  vtkSMPTools::Initialize(0);
}

// The kernels of every instruction set give the same bits: AVX where the CPU has it, and SSE2
// (VTKSHADING_NORMALS_SIMD=sse2), on meshes with locality, without it (renumbered points), and
// with needles, degenerate faces and far-off coordinates among well-shaped triangles (the
// precise path inside batches).
TEST(VertexNormals, InstructionSetsGiveTheSameBits)
{
  const char* asked = std::getenv("VTKSHADING_NORMALS_SIMD"); // set when ctest runs ...SSE2
  const std::string restore = asked ? asked : "";
  unsetenv("VTKSHADING_NORMALS_SIMD");
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
  EXPECT_STREQ(
    vtkVertexNormals::GetKernelInstructionSet(), __builtin_cpu_supports("avx") ? "AVX" : "SSE2");
#endif
  AnalyticMesh m = Sphere(300, 152, 0.2);
  auto hard = vtkSmartPointer<vtkPolyData>::New();
  hard->DeepCopy(m.Mesh);
  vtkPoints* pts = hard->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    if (i % 97 == 5)
    {
      pts->GetPoint(i + 1, p); // a degenerate face or two
    }
    else if (i % 89 == 7)
    {
      double q[3];
      pts->GetPoint(i + 1, q);
      for (int k = 0; k < 3; ++k)
      {
        p[k] = q[k] + 1e-5 * (p[k] - q[k]); // needles
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      p[k] += 1e4; // far from the origin: float cancellation in the edges
    }
    pts->SetPoint(i, p);
  }
  vtkSmartPointer<vtkPolyData> meshes[] = { m.Mesh, PermutePoints(m.Mesh), hard };
  for (vtkPolyData* mesh : meshes)
  {
    for (int w : kWeightings)
    {
      auto fast = RunFilter(mesh, w);
      setenv("VTKSHADING_NORMALS_SIMD", "sse2", 1);
      EXPECT_STREQ(vtkVertexNormals::GetKernelInstructionSet(), "SSE2");
      auto base = RunFilter(mesh, w);
      unsetenv("VTKSHADING_NORMALS_SIMD");
      EXPECT_TRUE(
        BitwiseEqual(fast->GetPointData()->GetNormals(), base->GetPointData()->GetNormals()))
        << vtkVertexNormals::GetWeightingAsString(w) << " on a mesh of " << mesh->GetNumberOfPolys()
        << " triangles";
    }
  }
  if (!restore.empty())
  {
    setenv("VTKSHADING_NORMALS_SIMD", restore.c_str(), 1);
  }
}

TEST(VertexNormals, PolygonsUseNewellNormals)
{
  // Quads of a UV sphere grid (no pole caps): each area-weighted point normal must equal the
  // normalised sum of its quads' Newell vectors, computed here independently.
  auto quadSphere = [](int nTheta, int rings, AnalyticMesh& tri)
  {
    tri = Sphere(nTheta, rings + 2, 0.2);
    vtkNew<vtkCellArray> quads;
    for (int i = 0; i < nTheta; ++i)
    {
      for (int j = 0; j + 1 < rings; ++j)
      {
        const vtkIdType q[4] = { 2 + i * rings + j, 2 + i * rings + j + 1,
          2 + ((i + 1) % nTheta) * rings + j + 1, 2 + ((i + 1) % nTheta) * rings + j };
        quads->InsertNextCell(4, q);
      }
    }
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(tri.Mesh->GetPoints());
    pd->SetPolys(quads);
    return pd;
  };
  AnalyticMesh tri;
  auto quadMesh = quadSphere(20, 10, tri);
  std::vector<double> sums(3 * quadMesh->GetNumberOfPoints(), 0.0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < quadMesh->GetNumberOfPolys(); ++c)
  {
    quadMesh->GetPolys()->GetCellAtId(c, ids);
    double n[3] = { 0, 0, 0 };
    for (int k = 0; k < 4; ++k)
    {
      double p[3], q[3];
      quadMesh->GetPoint(ids->GetId(k), p);
      quadMesh->GetPoint(ids->GetId((k + 1) % 4), q);
      n[0] += (p[1] - q[1]) * (p[2] + q[2]);
      n[1] += (p[2] - q[2]) * (p[0] + q[0]);
      n[2] += (p[0] - q[0]) * (p[1] + q[1]);
    }
    for (int k = 0; k < 4; ++k)
    {
      for (int j = 0; j < 3; ++j)
      {
        sums[3 * ids->GetId(k) + j] += n[j];
      }
    }
  }
  auto out = RunFilter(quadMesh, vtkVertexNormals::AREA);
  vtkDataArray* na = out->GetPointData()->GetNormals();
  double worst = 0.0;
  for (vtkIdType i = 2; i < na->GetNumberOfTuples(); ++i) // the poles are unreferenced
  {
    double u[3];
    na->GetTuple(i, u);
    worst = std::max(worst, Angle(u, &sums[3 * i]));
  }
  EXPECT_LT(worst, 1e-6);
  // Every weighting converges on polygons too (poles excluded: they have no faces).
  for (int w : kWeightings)
  {
    double previous = 1e9;
    for (int res : { 8, 16, 32 })
    {
      AnalyticMesh t;
      auto q = quadSphere(2 * res, res, t);
      auto o = RunFilter(q, w);
      EXPECT_TRUE(AllFinite(o->GetPointData()->GetNormals()));
      std::vector<double> exact = t.Normals;
      vtkNew<vtkFloatArray> ring;
      ring->SetNumberOfComponents(3);
      for (vtkIdType i = 2; i < q->GetNumberOfPoints(); ++i)
      {
        ring->InsertNextTuple(o->GetPointData()->GetNormals()->GetTuple(i));
      }
      exact.erase(exact.begin(), exact.begin() + 6);
      const double err = CompareNormals(ring, exact).Mean;
      EXPECT_LT(err, previous) << vtkVertexNormals::GetWeightingAsString(w);
      previous = err;
    }
  }
}

TEST(VertexNormals, StripsAgreeWithTriangles)
{
  AnalyticMesh m = Sphere(30, 16, 0.2);
  vtkNew<vtkStripper> stripper;
  stripper->SetInputData(m.Mesh);
  stripper->Update();
  vtkPolyData* strips = stripper->GetOutput();
  ASSERT_GT(strips->GetNumberOfStrips(), 0);
  for (int w : kWeightings)
  {
    auto a = RunFilter(m.Mesh, w);
    auto b = RunFilter(strips, w, true);
    EXPECT_LT(MaxAngle(a->GetPointData()->GetNormals(), b->GetPointData()->GetNormals()), 2e-5)
      << vtkVertexNormals::GetWeightingAsString(w);
    EXPECT_TRUE(AllFinite(b->GetCellData()->GetNormals()));
  }
}

TEST(VertexNormals, CellNormalsOfACube)
{
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkCleanPolyData> clean; // merge the 24 face points into 8 corners
  clean->SetInputConnection(cube->GetOutputPort());
  clean->Update();
  auto out = RunFilter(clean->GetOutput(), vtkVertexNormals::ANGLE, true);
  vtkDataArray* cn = out->GetCellData()->GetNormals();
  ASSERT_NE(cn, nullptr);
  ASSERT_EQ(cn->GetNumberOfTuples(), 6);
  for (vtkIdType c = 0; c < 6; ++c)
  {
    double n[3], center[3] = { 0, 0, 0 };
    cn->GetTuple(c, n);
    vtkNew<vtkIdList> ids;
    out->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      out->GetPoint(ids->GetId(k), p);
      for (int j = 0; j < 3; ++j)
      {
        center[j] += p[j] / ids->GetNumberOfIds();
      }
    }
    // Outward: along the face centre's direction, and a unit axis.
    EXPECT_NEAR(n[0] * center[0] + n[1] * center[1] + n[2] * center[2], 0.5, 1e-6);
    EXPECT_NEAR(std::fabs(n[0]) + std::fabs(n[1]) + std::fabs(n[2]), 1.0, 1e-6);
  }
  // The cube's corners: angle-weighted normal is the (1,1,1)/sqrt(3) diagonal.
  vtkDataArray* pn = out->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < pn->GetNumberOfTuples(); ++i)
  {
    double n[3], p[3];
    pn->GetTuple(i, n);
    out->GetPoint(i, p);
    for (int j = 0; j < 3; ++j)
    {
      EXPECT_NEAR(n[j], (p[j] > 0 ? 1 : -1) / std::sqrt(3.0), 1e-6);
    }
  }
}

TEST(VertexNormals, VertsAndLinesPassThroughWithOneWarning)
{
  AnalyticMesh m = Sphere(12, 8);
  vtkNew<vtkCellArray> verts, lines;
  const vtkIdType v[1] = { 3 };
  const vtkIdType l[2] = { 4, 5 };
  verts->InsertNextCell(1, v);
  lines->InsertNextCell(2, l);
  m.Mesh->SetVerts(verts);
  m.Mesh->SetLines(lines);
  vtkNew<vtkVertexNormals> f;
  vtkNew<MessageCatcher> catcher;
  catcher->Watch(f);
  f->SetInputData(m.Mesh);
  f->ComputeCellNormalsOn();
  f->Update();
  f->Modified();
  f->Update();
  EXPECT_EQ(catcher->Warnings.size(), 1u);
  EXPECT_TRUE(catcher->Errors.empty());
  EXPECT_EQ(f->GetOutput()->GetNumberOfVerts(), 1);
  EXPECT_EQ(f->GetOutput()->GetNumberOfLines(), 1);
  vtkDataArray* cn = f->GetOutput()->GetCellData()->GetNormals();
  ASSERT_EQ(cn->GetNumberOfTuples(), m.Mesh->GetNumberOfCells());
  EXPECT_EQ(cn->GetComponent(0, 0), 0.0);
  auto ref = RunFilter(Sphere(12, 8).Mesh, vtkVertexNormals::AREA);
  EXPECT_TRUE(
    BitwiseEqual(ref->GetPointData()->GetNormals(), f->GetOutput()->GetPointData()->GetNormals()));
}

TEST(VertexNormals, ProgressAndTopologyCache)
{
  AnalyticMesh m = Sphere(200, 100);
  vtkNew<vtkVertexNormals> f;
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&progress);
  cb->SetCallback(
    [](vtkObject* o, unsigned long, void* cd, void*)
    {
      static_cast<std::vector<double>*>(cd)->push_back(
        vtkAlgorithm::SafeDownCast(o)->GetProgress());
    });
  f->AddObserver(vtkCommand::ProgressEvent, cb);
  f->SetInputData(m.Mesh);
  f->Update();
  ASSERT_GE(progress.size(), 3u);
  EXPECT_EQ(progress.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_EQ(f->GetNumberOfTopologyBuilds(), 1);
  // Moving points keeps the topology cache, and the result equals a fresh filter's.
  vtkPoints* pts = m.Mesh->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    pts->SetPoint(i, p[0] * 1.5, p[1], p[2] * 0.7);
  }
  pts->Modified();
  f->Update();
  EXPECT_EQ(f->GetNumberOfTopologyBuilds(), 1);
  auto fresh = RunFilter(m.Mesh, vtkVertexNormals::AREA);
  EXPECT_TRUE(BitwiseEqual(
    fresh->GetPointData()->GetNormals(), f->GetOutput()->GetPointData()->GetNormals()));
  // Changing cells invalidates it.
  m.Mesh->GetPolys()->Modified();
  f->Update();
  EXPECT_EQ(f->GetNumberOfTopologyBuilds(), 2);
}

TEST(VertexNormals, ShippedBunny)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(VTKSHADING_DATA_DIR "/bunny.ply");
  reader->Update();
  ASSERT_EQ(reader->GetOutput()->GetNumberOfPolys(), 3674);
  for (int w : kWeightings)
  {
    vtkNew<vtkVertexNormals> f;
    f->SetInputConnection(reader->GetOutputPort());
    f->SetWeighting(w);
    f->Update();
    EXPECT_TRUE(AllFinite(f->GetOutput()->GetPointData()->GetNormals()));
    // Every bunny point is referenced; the scan has holes but no cancelling faces.
    EXPECT_LT(f->GetNumberOfFallbackNormals(), 5);
  }
}
