// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingSurfaces.h"

#include "vtkShadingSceneReader.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cstring>
#include <functional>

namespace
{
// Appends `from`'s cells to `to` with point ids shifted by `shift`.
void AppendCells(vtkCellArray* from, vtkIdType shift, vtkCellArray* to)
{
  vtkNew<vtkIdList> ids;
  const vtkIdType n = from->GetNumberOfCells();
  for (vtkIdType c = 0; c < n; ++c)
  {
    from->GetCellAtId(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      ids->SetId(k, ids->GetId(k) + shift);
    }
    to->InsertNextCell(ids);
  }
}

void HashCombine(size_t& seed, size_t value)
{
  seed ^= value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2);
}
}

namespace vtkShadingSurfaces
{

int Collect(vtkRenderer* renderer, vtkPolyData* out)
{
  out->Initialize();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkCellArray> strips;
  const std::vector<vtkShadingScene::SceneMesh> meshes = vtkShadingScene::Meshes(renderer);
  vtkNew<vtkMatrix4x4> m;
  for (const vtkShadingScene::SceneMesh& mesh : meshes)
  {
    m->DeepCopy(mesh.Matrix);
    const vtkIdType shift = points->GetNumberOfPoints();
    const vtkIdType n = mesh.Data->GetNumberOfPoints();
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[4] = { 0.0, 0.0, 0.0, 1.0 }, q[4];
      mesh.Data->GetPoint(i, p);
      m->MultiplyPoint(p, q);
      points->InsertNextPoint(q[0] / q[3], q[1] / q[3], q[2] / q[3]);
    }
    AppendCells(mesh.Data->GetPolys(), shift, polys);
    AppendCells(mesh.Data->GetStrips(), shift, strips);
  }
  out->SetPoints(points);
  out->SetPolys(polys);
  out->SetStrips(strips);
  return static_cast<int>(meshes.size());
}

vtkMTimeType Signature(vtkRenderer* renderer)
{
  size_t seed = 0;
  for (const vtkShadingScene::SceneMesh& mesh : vtkShadingScene::Meshes(renderer))
  {
    HashCombine(seed, std::hash<const void*>()(mesh.Data));
    HashCombine(seed, std::hash<vtkMTimeType>()(mesh.DataTime));
    for (double v : mesh.Matrix)
    {
      HashCombine(seed, std::hash<double>()(v));
    }
  }
  return static_cast<vtkMTimeType>(seed);
}

} // namespace vtkShadingSurfaces
