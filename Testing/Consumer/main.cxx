// SPDX-License-Identifier: BSD-3-Clause
// vtkshading-consumer: checks that an installed vtkShading can be found, linked and run.
#include "vtkVertexNormals.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <cstdio>

int main()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);

  vtkNew<vtkVertexNormals> normals;
  normals->SetInputConnection(sphere->GetOutputPort());
  normals->SetWeightingToMax();
  normals->Update();

  vtkPolyData* out = normals->GetOutput();
  const vtkIdType numPts = out->GetNumberOfPoints();
  vtkDataArray* n = out->GetPointData()->GetNormals();
  if (numPts == 0 || !n)
  {
    std::fprintf(
      stderr, "consumer: no point normals (%lld points)\n", static_cast<long long>(numPts));
    return 1;
  }
  if (n->GetNumberOfComponents() != 3 || n->GetNumberOfTuples() != numPts)
  {
    std::fprintf(stderr, "consumer: %lld normals of %d components for %lld points\n",
      static_cast<long long>(n->GetNumberOfTuples()), n->GetNumberOfComponents(),
      static_cast<long long>(numPts));
    return 1;
  }
  for (vtkIdType i = 0; i < numPts; ++i)
  {
    double v[3];
    n->GetTuple(i, v);
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(std::fabs(len - 1.0) < 1e-5))
    {
      std::fprintf(stderr, "consumer: normal %lld has length %g\n", static_cast<long long>(i), len);
      return 1;
    }
  }
  std::printf("consumer: %lld normals OK\n", static_cast<long long>(numPts));
  return 0;
}
