// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingSceneExtras.h"

#include "vtkActor.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>

namespace vtkShadingScene
{

int AppendCompositeBlocks(vtkActor* actor, vtkMapper* mapper, std::vector<SceneMesh>& meshes)
{
  vtkCompositeDataSet* cds = vtkCompositeDataSet::SafeDownCast(mapper->GetInputDataObject(0, 0));
  if (!cds)
  {
    return 0;
  }
  vtkCompositePolyDataMapper2* cpdm = vtkCompositePolyDataMapper2::SafeDownCast(mapper);
  vtkCompositeDataDisplayAttributes* attributes =
    cpdm ? cpdm->GetCompositeDataDisplayAttributes() : nullptr;
  vtkNew<vtkMatrix4x4> m;
  actor->GetMatrix(m);
  int appended = 0;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cds->NewIterator());
  it->SkipEmptyNodesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkDataObject* block = it->GetCurrentDataObject();
    vtkPolyData* pd = vtkPolyData::SafeDownCast(block);
    if (!pd || !pd->GetPoints() || pd->GetNumberOfPoints() == 0)
    {
      continue;
    }
    if (attributes && attributes->HasBlockVisibility(block) &&
      !attributes->GetBlockVisibility(block))
    {
      continue;
    }
    SceneMesh source;
    source.Actor = actor;
    source.Data = pd;
    source.Block = true;
    source.DataTime = pd->GetMTime();
    std::copy(m->GetData(), m->GetData() + 16, source.Matrix);
    meshes.push_back(source);
    ++appended;
  }
  return appended;
}

bool AppendOccluders(vtkPolyData* occluders, std::vector<vtkShadingCore::ReferenceMesh>& meshes)
{
  if (!occluders || !occluders->GetPoints() || occluders->GetNumberOfPoints() == 0)
  {
    return false;
  }
  vtkShadingCore::ReferenceMesh mesh;
  Triangulate(occluders, mesh.Triangles);
  if (mesh.Triangles.empty())
  {
    return false;
  }
  const vtkIdType n = occluders->GetNumberOfPoints();
  mesh.Points.resize(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    occluders->GetPoint(i, p);
    mesh.Points[static_cast<size_t>(i)] = glm::dvec3(p[0], p[1], p[2]);
  }
  mesh.Normals.assign(static_cast<size_t>(n), glm::dvec3(0.0)); // face normals
  meshes.push_back(std::move(mesh));
  return true;
}

} // namespace vtkShadingScene
