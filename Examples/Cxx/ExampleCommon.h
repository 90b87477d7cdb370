// SPDX-License-Identifier: BSD-3-Clause
// Shared bits of the C++ examples: a lit actor, a positional light, and PNG output.
#ifndef ExampleCommon_h
#define ExampleCommon_h

#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkBlinnPhongPass.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>

inline vtkSmartPointer<vtkActor> LitActor(vtkAlgorithm* source, double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetDiffuseColor(r, g, b);
  actor->GetProperty()->SetSpecular(0.4);
  vtkBlinnPhongPass::SetActorSpecularPower(actor, 80.0);
  return actor;
}

inline void AddPointLight(vtkRenderer* ren, double x, double y, double z, double intensity)
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(true);
  light->SetConeAngle(180.0);
  light->SetPosition(x, y, z);
  light->SetIntensity(intensity);
  ren->AddLight(light);
}

inline void UseBlinnPhong(vtkRenderer* ren, int frequency)
{
  vtkNew<vtkBlinnPhongPass> pass;
  pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
  pass->SetFrequency(frequency);
  ren->SetPass(pass);
}

inline int WritePNG(vtkRenderWindow* window, const char* path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path);
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  std::printf("wrote %s\n", path);
  return 0;
}

#endif
