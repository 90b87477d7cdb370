// SPDX-License-Identifier: BSD-3-Clause
// See vtkshadeIrradiance.h.
#include "vtkshadeIrradiance.h"

#include "vtkshadeArguments.h"
#include "vtkshadeErrors.h"
#include "vtkshadeScene.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightVisibility.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkXMLPolyDataWriter.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

namespace vtkshade
{
namespace
{

// p through the 4x4 matrix m (homogeneous, w = 1).
void TransformPoint(vtkMatrix4x4* m, const double p[3], double out[3])
{
  const double in[4] = { p[0], p[1], p[2], 1.0 };
  double h[4];
  m->MultiplyPoint(in, h);
  for (int k = 0; k < 3; ++k)
  {
    out[k] = h[3] != 0.0 ? h[k] / h[3] : h[k];
  }
}

} // namespace

std::vector<vtkSmartPointer<vtkLight>> WorldLights(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  std::vector<vtkSmartPointer<vtkLight>> lights;
  vtkLightCollection* collection = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  collection->InitTraversal(it);
  while (vtkLight* source = collection->GetNextLight(it))
  {
    double position[3], focal[3];
    if (source->LightTypeIsHeadlight())
    {
      camera->GetPosition(position);
      camera->GetFocalPoint(focal);
    }
    else if (source->LightTypeIsCameraLight())
    {
      vtkMatrix4x4* toWorld = camera->GetCameraLightTransformMatrix();
      TransformPoint(toWorld, source->GetPosition(), position);
      TransformPoint(toWorld, source->GetFocalPoint(), focal);
    }
    else
    {
      source->GetTransformedPosition(position);
      source->GetTransformedFocalPoint(focal);
    }
    auto light = vtkSmartPointer<vtkLight>::New();
    light->DeepCopy(source);
    light->SetTransformMatrix(nullptr);
    light->SetLightTypeToSceneLight();
    light->SetPosition(position);
    light->SetFocalPoint(focal);
    lights.push_back(light);
  }
  return lights;
}

void WriteIrradiance(const Scene& scene, const Options& o, CapturingOutputWindow* log)
{
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkLightVisibility> visibility;
  visibility->SetInputData(scene.Mesh);
  if (scene.Ground)
  {
    visibility->SetOccluderData(scene.Ground); // the mesh occludes too, as in the image
  }
  const std::vector<vtkSmartPointer<vtkLight>> lights = WorldLights(scene.Renderer);
  for (vtkLight* light : lights)
  {
    visibility->AddLight(light);
  }
  visibility->SetAmbientOcclusionSamples(o.AOSamples);
  UpdateOrFail(visibility, log, "cannot compute the irradiance of '" + o.Input + "'");
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(o.Irradiance.c_str());
  writer->SetInputData(visibility->GetOutput());
  log->Clear();
  if (writer->Write() == 0 || !log->Errors.empty() || writer->GetErrorCode() != 0)
  {
    Fail("cannot write '" + o.Irradiance + "'" +
      (log->Errors.empty() ? "" : ": " + log->Errors.front()));
  }
  if (!o.Quiet)
  {
    const std::string ao = o.AOSamples > 0 ? ", AO " + std::to_string(o.AOSamples) + " rays" : "";
    char line[160];
    std::snprintf(line, sizeof(line), "irradiance: %zu lights%s, %lld rays in %.3f s; wrote ",
      lights.size(), ao.c_str(), static_cast<long long>(visibility->GetNumberOfRaysLastExecute()),
      seconds);
    std::cout << line << o.Irradiance << "\n";
  }
}

} // namespace vtkshade
