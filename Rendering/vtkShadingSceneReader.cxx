// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingSceneReader.h"
#include "vtkShadingSceneExtras.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkAlgorithm.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShadingActorKeys.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace vtkShadingScene
{

namespace
{
glm::dvec3 V3(const double v[3])
{
  return { v[0], v[1], v[2] };
}

glm::dvec3 TransformPoint(vtkMatrix4x4* m, const glm::dvec3& p)
{
  const double in[4] = { p.x, p.y, p.z, 1.0 };
  double out[4];
  m->MultiplyPoint(in, out);
  return glm::dvec3(out[0], out[1], out[2]) / out[3];
}
}

SceneLight LightAt(
  vtkLight* light, const glm::dvec3& pos, const glm::dvec3& focal, vtkShadingCore::Falloff falloff)
{
  SceneLight s;
  s.FocalPoint = focal;
  vtkShadingCore::BlinnPhongLight& l = s.Light;
  l.DiffuseI = light->GetIntensity() * V3(light->GetDiffuseColor());
  l.SpecularI = light->GetIntensity() * V3(light->GetSpecularColor());
  l.Positional = light->GetPositional() != 0;
  l.Position = pos;
  l.Mode = falloff;
  l.Attenuation = V3(light->GetAttenuationValues());
  const glm::dvec3 axis = focal - pos;
  const double al = std::sqrt(glm::dot(axis, axis));
  // Towards the light; a light whose focal point is its position points down -z.
  l.ToLight = al > 0.0 ? -axis / al : glm::dvec3(0.0, 0.0, 1.0);
  l.Spot = l.Positional && light->GetConeAngle() < 90.0;
  l.SpotDirection = -l.ToLight;
  l.CosCone = std::cos(vtkMath::RadiansFromDegrees(light->GetConeAngle()));
  l.SpotExponent = std::max(0.0, light->GetExponent());
  l.ShadowAttenuation =
    std::min(1.0, std::max(0.0, static_cast<double>(light->GetShadowAttenuation())));
  return s;
}

std::vector<SceneLight> Lights(vtkRenderer* renderer, vtkShadingCore::Falloff falloff)
{
  std::vector<SceneLight> result;
  vtkCamera* cam = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> camToWorld;
  camToWorld->DeepCopy(cam->GetViewTransformMatrix());
  camToWorld->Invert();
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || !(light->GetIntensity() > 0.0))
    {
      continue;
    }
    glm::dvec3 pos = V3(light->GetPosition()), focal = V3(light->GetFocalPoint());
    if (light->LightTypeIsHeadlight())
    {
      pos = V3(cam->GetPosition());
      focal = V3(cam->GetFocalPoint());
    }
    else if (light->LightTypeIsCameraLight())
    {
      pos = TransformPoint(camToWorld, pos);
      focal = TransformPoint(camToWorld, focal);
    }
    else if (vtkMatrix4x4* lm = light->GetTransformMatrix())
    {
      pos = TransformPoint(lm, pos);
      focal = TransformPoint(lm, focal);
    }
    SceneLight s = LightAt(light, pos, focal, falloff);
    s.FollowsCamera = !light->LightTypeIsSceneLight();
    result.push_back(s);
  }
  return result;
}

vtkIdType Triangulate(vtkPolyData* pd, std::vector<glm::u32vec3>& triangles)
{
  const vtkIdType n = pd->GetNumberOfPoints();
  vtkNew<vtkIdList> ids;
  auto addTri = [&](vtkIdType a, vtkIdType b, vtkIdType c)
  {
    if (a >= 0 && b >= 0 && c >= 0 && a < n && b < n && c < n)
    {
      triangles.push_back(
        { static_cast<unsigned>(a), static_cast<unsigned>(b), static_cast<unsigned>(c) });
    }
  };
  const size_t first = triangles.size();
  vtkCellArray* polys = pd->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, ids);
    for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k)
    {
      addTri(ids->GetId(0), ids->GetId(k), ids->GetId(k + 1));
    }
  }
  const vtkIdType polygonTriangles = static_cast<vtkIdType>(triangles.size() - first);
  vtkCellArray* strips = pd->GetStrips();
  for (vtkIdType c = 0; c < strips->GetNumberOfCells(); ++c)
  {
    strips->GetCellAtId(c, ids);
    for (vtkIdType k = 0; k + 2 < ids->GetNumberOfIds(); ++k)
    {
      if (k & 1)
      {
        addTri(ids->GetId(k + 1), ids->GetId(k), ids->GetId(k + 2));
      }
      else
      {
        addTri(ids->GetId(k), ids->GetId(k + 1), ids->GetId(k + 2));
      }
    }
  }
  return polygonTriangles;
}

namespace
{
// A lit actor's triangles in world coordinates.
void AddMesh(vtkActor* actor, vtkPolyData* pd, vtkMatrix4x4* m, SceneMesh& source,
  std::vector<vtkShadingCore::ReferenceMesh>& meshes)
{
  // Normal matrix: inverse transpose of the upper 3x3.
  vtkNew<vtkMatrix3x3> nm;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      nm->SetElement(i, j, m->GetElement(i, j));
    }
  }
  nm->Invert();
  nm->Transpose();

  vtkShadingCore::ReferenceMesh mesh;
  const vtkIdType n = pd->GetNumberOfPoints();
  mesh.Points.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    mesh.Points[i] = TransformPoint(m, V3(p));
  }
  vtkDataArray* normals = pd->GetPointData()->GetNormals();
  mesh.Normals.assign(n, glm::dvec3(0.0)); // none: the face normal is used everywhere
  if (normals && normals->GetNumberOfTuples() == n && normals->GetNumberOfComponents() == 3)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      double v[3], w[3];
      normals->GetTuple(i, v);
      nm->MultiplyPoint(v, w);
      mesh.Normals[i] = vtkShadingCore::SafeNormalize(V3(w), glm::dvec3(0.0));
    }
  }
  source.PolygonTriangles = Triangulate(pd, mesh.Triangles);
  vtkProperty* prop = actor->GetProperty();
  const glm::dvec3 ac = V3(prop->GetAmbientColor()), dc = V3(prop->GetDiffuseColor()),
                   sc = V3(prop->GetSpecularColor());
  mesh.Material.Ambient = prop->GetAmbient() * ac;
  mesh.Material.Diffuse = prop->GetDiffuse() * dc;
  mesh.Material.Specular = prop->GetSpecular() * sc;
  mesh.Material.Power = prop->GetSpecularPower();
  mesh.Opacity = prop->GetOpacity();
  // vtkProperty clamps SpecularPower to [0, 128]; the pass's actor key lifts that limit.
  vtkInformation* keys = actor->GetPropertyKeys();
  if (keys && keys->Has(vtkShadingActorKeys::SPECULAR_POWER()))
  {
    mesh.Material.Power = keys->Get(vtkShadingActorKeys::SPECULAR_POWER());
  }
  meshes.push_back(std::move(mesh));
}
}

SceneMaterials Materials(vtkRenderer* renderer)
{
  SceneMaterials result;
  const double* ia = renderer->GetAmbient();
  const bool sceneAmbient = ia[0] != 0.0 || ia[1] != 0.0 || ia[2] != 0.0;
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* a = actors->GetNextActor(it))
  {
    if (!a->GetVisibility())
    {
      continue;
    }
    for (vtkProperty* p : { a->GetProperty(), a->GetBackfaceProperty() })
    {
      if (!p || !p->GetLighting())
      {
        continue;
      }
      result.AnySurface = true;
      result.Translucent = result.Translucent || p->GetOpacity() < 1.0;
      const double* sc = p->GetSpecularColor();
      result.Ambient = result.Ambient || (sceneAmbient && p->GetAmbient() > 0.0);
      result.Specular =
        result.Specular || (p->GetSpecular() > 0.0 && (sc[0] > 0.0 || sc[1] > 0.0 || sc[2] > 0.0));
    }
  }
  return result;
}

std::vector<SceneMesh> Meshes(vtkRenderer* renderer)
{
  std::vector<SceneMesh> result;
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    vtkMapper* mapper = actor->GetMapper();
    vtkProperty* prop = actor->GetProperty();
    if (!actor->GetVisibility() || !mapper || !prop->GetLighting() ||
      prop->GetRepresentation() != VTK_SURFACE)
    {
      continue;
    }
    if (mapper->GetNumberOfInputConnections(0) > 0)
    {
      mapper->GetInputAlgorithm()->Update(); // bring the pipeline up to date, as a render would
    }
    vtkPolyData* pd = vtkPolyData::SafeDownCast(mapper->GetInput());
    if (!pd)
    {
      AppendCompositeBlocks(actor, mapper, result); // composite data: its poly-data blocks
      continue;
    }
    if (!pd->GetPoints() || pd->GetNumberOfPoints() == 0)
    {
      continue;
    }
    SceneMesh source;
    source.Actor = actor;
    source.Data = pd;
    source.DataTime = pd->GetMTime();
    vtkNew<vtkMatrix4x4> m;
    actor->GetMatrix(m);
    std::copy(m->GetData(), m->GetData() + 16, source.Matrix);
    result.push_back(source);
  }
  return result;
}

void ReferenceMeshes(
  std::vector<SceneMesh>& sources, std::vector<vtkShadingCore::ReferenceMesh>& meshes)
{
  vtkNew<vtkMatrix4x4> m;
  for (SceneMesh& source : sources)
  {
    m->DeepCopy(source.Matrix);
    AddMesh(source.Actor, source.Data, m, source, meshes);
  }
}

//------------------------------------------------------------------------------
std::string CellsProblem(vtkPolyData* pd)
{
  const vtkIdType n = pd->GetNumberOfPoints();
  vtkCellArray* arrays[4] = { pd->GetVerts(), pd->GetLines(), pd->GetPolys(), pd->GetStrips() };
  const char* names[4] = { "vertex", "line", "polygon", "strip" };
  for (int a = 0; a < 4; ++a)
  {
    vtkCellArray* cells = arrays[a];
    if (!cells)
    {
      continue;
    }
    if (!cells->IsValid())
    {
      return std::string("its ") + names[a] + " cell array is inconsistent (offsets)";
    }
    vtkIdType npts;
    const vtkIdType* ids;
    for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
    {
      cells->GetCellAtId(c, npts, ids);
      for (vtkIdType k = 0; k < npts; ++k)
      {
        if (ids[k] < 0 || ids[k] >= n)
        {
          return std::string(names[a]) + " cell " + std::to_string(c) + " has the point id " +
            std::to_string(ids[k]) + ", out of range [0, " + std::to_string(n) + ")";
        }
      }
    }
  }
  return std::string();
}

} // namespace vtkShadingScene
