// SPDX-License-Identifier: BSD-3-Clause
// Part 1 of vtkshading-study: the accuracy of the vertex normals (normals_accuracy.md/csv).
#include "vtkShadingStudy.h"

#include "vtkShadingAnalyticMeshes.h"
#include "vtkVertexNormals.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSMPTools.h"
#include "vtkTriangleMeshPointNormals.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

using namespace vtkShadingExamples;

namespace
{
struct Method
{
  std::string Name;
  std::function<vtkSmartPointer<vtkDataArray>(vtkPolyData*)> Run;
};

std::vector<Method> Methods()
{
  std::vector<Method> m;
  for (int w : { vtkVertexNormals::UNIFORM, vtkVertexNormals::AREA, vtkVertexNormals::ANGLE,
         vtkVertexNormals::MAX })
  {
    m.push_back({ std::string(vtkVertexNormals::GetWeightingAsString(w)),
      [w](vtkPolyData* pd)
      {
        vtkNew<vtkVertexNormals> f;
        f->SetWeighting(w);
        f->SetInputData(pd);
        f->Update();
        return vtkSmartPointer<vtkDataArray>(f->GetOutput()->GetPointData()->GetNormals());
      } });
  }
  m.push_back({ "vtkPolyDataNormals",
    [](vtkPolyData* pd)
    {
      vtkNew<vtkPolyDataNormals> f;
      f->SplittingOff();
      f->ConsistencyOff();
      f->SetInputData(pd);
      f->Update();
      return vtkSmartPointer<vtkDataArray>(f->GetOutput()->GetPointData()->GetNormals());
    } });
  m.push_back({ "vtkTriangleMeshPointNormals",
    [](vtkPolyData* pd)
    {
      vtkNew<vtkTriangleMeshPointNormals> f;
      f->SetInputData(pd);
      f->Update();
      return vtkSmartPointer<vtkDataArray>(f->GetOutput()->GetPointData()->GetNormals());
    } });
  return m;
}
}

namespace vtkShadingStudy
{

std::string RunNormalsStudy(const std::string& out, StudyMode mode)
{
  const std::vector<Method> methods = Methods();
  std::vector<int> levels = { 8, 16, 32, 64, 128 };
  if (mode == StudyMode::Full)
  {
    levels.push_back(256);
    levels.push_back(512);
  }
  else if (mode == StudyMode::Smoke)
  {
    levels = { 8, 16 };
  }
  std::ostringstream md, csv;
  csv << "surface,mesh,triangles,method,mean_deg,max_deg,time_ms\n";
  md << "# Vertex normals: angular error against analytic normals\n\n"
     << "Mean and max angle (degrees) between the computed and the exact normal, over all points; "
        "time is the median of repeated runs ("
     << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads, SMP " << vtkSMPTools::GetBackend()
     << ").\n"
     << "`vtkPolyDataNormals` (splitting and consistency off) averages unit face normals; "
        "`vtkTriangleMeshPointNormals` weights by area.\n\n"
     << "| surface | mesh | triangles | method | mean ° | max ° | ms |\n"
     << "|---|---|---:|---|---:|---:|---:|\n";
  const int total = 3 * 2 * static_cast<int>(levels.size());
  int done = 0;
  for (const char* surface : { "sphere", "torus", "ellipsoid" })
  {
    for (double jitter : { 0.0, 0.2 })
    {
      for (int level : levels)
      {
        AnalyticMesh m;
        if (!std::strcmp(surface, "sphere"))
        {
          m = Sphere(level, level / 2 + 1, jitter);
        }
        else if (!std::strcmp(surface, "torus"))
        {
          m = Torus(level, level / 2, jitter);
        }
        else
        {
          m = Ellipsoid(level, level / 2 + 1, jitter);
        }
        const long long tris = m.Mesh->GetNumberOfPolys();
        const int reps = tris < 20000 ? 7 : 3;
        for (const Method& meth : methods)
        {
          vtkSmartPointer<vtkDataArray> n = meth.Run(m.Mesh);
          const AngularError e = CompareNormals(n, m.Normals);
          const double ms = MedianMs([&] { meth.Run(m.Mesh); }, reps);
          const char* kind = jitter > 0 ? "jittered" : "regular";
          char line[512];
          std::snprintf(line, sizeof(line), "| %s | %s | %lld | %s | %.4g | %.4g | %.3f |\n",
            surface, kind, tris, meth.Name.c_str(), e.Mean, e.Max, ms);
          md << line;
          csv << surface << "," << kind << "," << tris << "," << meth.Name << "," << e.Mean << ","
              << e.Max << "," << ms << "\n";
        }
        ++done;
        std::fprintf(stderr, "\r[%d/%d] normals study", done, total);
      }
    }
  }
  std::fprintf(stderr, "\n");

  // The bunny: no analytic truth; report how far each method is from Max's weights.
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(BunnyPath().c_str());
  reader->Update();
  vtkPolyData* b = reader->GetOutput();
  if (b->GetNumberOfPolys() > 0)
  {
    vtkSmartPointer<vtkDataArray> ref = methods[3].Run(b);
    std::vector<double> refN(3 * b->GetNumberOfPoints());
    for (vtkIdType i = 0; i < b->GetNumberOfPoints(); ++i)
    {
      ref->GetTuple(i, &refN[3 * i]);
    }
    md << "\n## Stanford bunny (" << b->GetNumberOfPolys()
       << " triangles): no analytic truth, so the angle is measured from the Max-weighted "
          "normals\n\n| method | mean ° from Max | max ° from Max | ms |\n|---|---:|---:|---:|\n";
    for (const Method& meth : methods)
    {
      const AngularError e = CompareNormals(meth.Run(b), refN);
      const double ms = MedianMs([&] { meth.Run(b); }, 9);
      char line[256];
      std::snprintf(
        line, sizeof(line), "| %s | %.4g | %.4g | %.3f |\n", meth.Name.c_str(), e.Mean, e.Max, ms);
      md << line;
      csv << "bunny,scan," << b->GetNumberOfPolys() << "," << meth.Name << "," << e.Mean << ","
          << e.Max << "," << ms << "\n";
    }
  }
  else
  {
    std::fprintf(stderr, "vtkshading-study: bunny not found at %s; skipped\n", BunnyPath().c_str());
  }

  std::ofstream(out + "/normals_accuracy.md") << md.str();
  std::ofstream(out + "/normals_accuracy.csv") << csv.str();
  return md.str();
}

} // namespace vtkShadingStudy
