// SPDX-License-Identifier: BSD-3-Clause
// Thread safety of vtkVertexNormals (issue 16): several filters executing at once on different
// inputs from std::threads, each repeatedly and with the parallel path inside, and vtkSMPTools
// at 1..N threads; every result must equal, bit for bit, the one computed first with a single
// thread. Run under ThreadSanitizer by the TSan preset (label "threads").
#include "vtkShadingAnalyticMeshes.h"
#include "vtkShadingTestUtilities.h"
#include "vtkVertexNormals.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

using namespace vtkShadingTest;
using namespace vtkShadingExamples;

namespace
{
struct Job
{
  vtkSmartPointer<vtkPolyData> Mesh;
  int Weighting;
  vtkSmartPointer<vtkFloatArray> Expected;
};

vtkSmartPointer<vtkFloatArray> Normals(vtkPolyData* mesh, int w)
{
  vtkNew<vtkVertexNormals> f;
  f->SetWeighting(w);
  f->SetInputData(mesh);
  f->Update();
  auto copy = vtkSmartPointer<vtkFloatArray>::New();
  copy->DeepCopy(f->GetOutput()->GetPointData()->GetNormals());
  return copy;
}

// Different inputs: sizes on both sides of the serial threshold, float and double points, a
// renumbered copy (the poor-locality path), every weighting.
std::vector<Job> MakeJobs()
{
  std::vector<Job> jobs;
  const int sizes[] = { 12, 40, 90, 160 };
  for (int k = 0; k < 8; ++k)
  {
    AnalyticMesh m = Sphere(sizes[k % 4], sizes[k % 4] / 2 + 3, 0.1 * (k + 1));
    vtkSmartPointer<vtkPolyData> mesh = m.Mesh;
    if (k == 5)
    {
      mesh = PermutePoints(mesh);
    }
    if (k % 3 == 1)
    {
      vtkNew<vtkPoints> pts;
      pts->SetDataTypeToDouble();
      pts->DeepCopy(mesh->GetPoints());
      mesh->SetPoints(pts);
    }
    jobs.push_back({ mesh, k % 4, nullptr });
  }
  return jobs;
}
}

TEST(Threads, ConcurrentFiltersOnDifferentInputsMatchSerial)
{
  vtkSMPTools::Initialize(1);
  std::vector<Job> jobs = MakeJobs();
  for (Job& j : jobs)
  {
    j.Expected = Normals(j.Mesh, j.Weighting);
  }
  vtkSMPTools::Initialize(std::max(2, static_cast<int>(std::thread::hardware_concurrency())));
  std::atomic<int> mismatches{ 0 };
  std::vector<std::thread> threads;
  for (const Job& j : jobs)
  {
    threads.emplace_back(
      [&mismatches, &j]
      {
        vtkNew<vtkVertexNormals> f; // one filter per thread, re-executed (cache and scratch)
        f->SetWeighting(j.Weighting);
        f->SetInputData(j.Mesh);
        for (int rep = 0; rep < 4; ++rep)
        {
          f->Modified();
          f->Update();
          mismatches +=
            BitwiseEqual(f->GetOutput()->GetPointData()->GetNormals(), j.Expected) ? 0 : 1;
        }
      });
  }
  for (std::thread& t : threads)
  {
    t.join();
  }
  EXPECT_EQ(mismatches.load(), 0);
}

TEST(Threads, OneToNThreadsMatchSerial)
{
  std::vector<Job> jobs = MakeJobs();
  vtkSMPTools::Initialize(1);
  for (Job& j : jobs)
  {
    j.Expected = Normals(j.Mesh, j.Weighting);
  }
  // Filters kept across thread counts (the poor-locality split follows the count) and new ones.
  std::vector<vtkSmartPointer<vtkVertexNormals>> kept;
  for (const Job& j : jobs)
  {
    kept.push_back(vtkSmartPointer<vtkVertexNormals>::New());
    kept.back()->SetWeighting(j.Weighting);
    kept.back()->SetInputData(j.Mesh);
  }
  const int maxThreads = std::max(4, static_cast<int>(std::thread::hardware_concurrency()));
  for (int n = 1; n <= maxThreads; ++n)
  {
    vtkSMPTools::Initialize(n);
    for (size_t k = 0; k < jobs.size(); ++k)
    {
      EXPECT_TRUE(BitwiseEqual(Normals(jobs[k].Mesh, jobs[k].Weighting), jobs[k].Expected))
        << n << " threads, job " << k;
      kept[k]->Modified();
      kept[k]->Update();
      EXPECT_TRUE(
        BitwiseEqual(kept[k]->GetOutput()->GetPointData()->GetNormals(), jobs[k].Expected))
        << n << " threads, kept filter, job " << k;
    }
  }
  vtkSMPTools::Initialize(maxThreads);
}
