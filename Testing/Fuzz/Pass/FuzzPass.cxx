// SPDX-License-Identifier: BSD-3-Clause
// Fuzz harness 3: bytes -> vtkBlinnPhongPass in one offscreen window kept for the whole process
// (the cases are batched: each input changes the scene and the settings the previous one left):
// meshes with hard coordinates (NaN, 1e30, offsets near Embree's 1.8e18 bound, degenerate
// triangles), actor transforms, materials and the specular-power key, lights (positional, spot,
// headlight; hard intensities), ambient, camera (far, parallel), frequency, falloff, minimum
// distance, shadows and AO, toggled between up to three frames per input.
//
// The promise checked: no crash, no Embree assertion, no GL error left by the pass, and frame
// counters that add up (primary + shadow + AO = rays). Run it under xvfb-run -a.
#include "vtkShadingFuzzInput.h"

#include "vtkActor.h"
#include "vtkBlinnPhongPass.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtk_glew.h"

#include <cstdint>

using vtkShadingFuzz::Input;

namespace
{

struct Window
{
  vtkNew<vtkRenderWindow> RenderWindow;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkBlinnPhongPass> Pass;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkPolyData> Meshes[2];
  vtkNew<vtkPolyDataMapper> Mappers[2];
  vtkNew<vtkActor> Actors[2];
  Window()
  {
    vtkObject::GlobalWarningDisplayOff();
    this->RenderWindow->SetOffScreenRendering(1);
    this->RenderWindow->SetMultiSamples(0);
    this->RenderWindow->SetSize(48, 40);
    this->RenderWindow->AddRenderer(this->Renderer);
    this->Renderer->AutomaticLightCreationOff();
    this->Pass->SetDelegatePass(this->Steps);
    this->Renderer->SetPass(this->Pass);
    for (int k = 0; k < 2; ++k)
    {
      this->Mappers[k]->SetInputData(this->Meshes[k]);
      this->Actors[k]->SetMapper(this->Mappers[k]);
      this->Renderer->AddActor(this->Actors[k]);
    }
  }
};

// A mesh of valid cells (ids in range: stock VTK mappers index them unchecked) over hard points.
void Mesh(Input& in, vtkPolyData* pd)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  const int n = static_cast<int>(in.Int(0, 16));
  const double offset = in.OneIn(8) ? in.Double(1e19) : 0.0;
  for (int i = 0; i < n; ++i)
  {
    const double x = in.Double(), y = in.Double();
    points->InsertNextPoint(offset + x, y, in.Double());
    const double nx = in.Double(1.0), ny = in.Double(1.0);
    normals->InsertNextTuple3(nx, ny, in.Double(1.0));
  }
  vtkNew<vtkCellArray> polys, strips;
  for (int t = static_cast<int>(in.Int(0, n > 0 ? 16 : 0)); t > 0; --t)
  {
    const int size = static_cast<int>(in.Int(3, 5));
    polys->InsertNextCell(size);
    for (int k = 0; k < size; ++k)
    {
      polys->InsertCellPoint(in.Int(0, n - 1));
    }
  }
  if (n >= 3 && in.OneIn(4))
  {
    strips->InsertNextCell(n);
    for (int k = 0; k < n; ++k)
    {
      strips->InsertCellPoint(k);
    }
  }
  pd->Initialize();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->SetStrips(strips);
  if (in.Bool())
  {
    pd->GetPointData()->SetNormals(normals);
  }
}

void Lights(Input& in, vtkRenderer* ren)
{
  ren->RemoveAllLights();
  for (int k = static_cast<int>(in.Int(0, 3)); k > 0; --k)
  {
    vtkNew<vtkLight> light;
    light->SetLightType(static_cast<int>(in.Int(1, 3)));
    light->SetPositional(in.Bool());
    const double x = in.Double(10.0), y = in.Double(10.0);
    light->SetPosition(x, y, in.OneIn(8) ? in.Double(1e19) : in.Double(10.0));
    light->SetFocalPoint(0.0, 0.0, 0.0);
    light->SetIntensity(in.OneIn(8) ? in.Double(1e30) : in.Double(2.0));
    light->SetConeAngle(in.Double(100.0));
    light->SetExponent(in.Double(10.0));
    light->SetAttenuationValues(in.Double(1.0), in.Double(1.0), in.Double(1.0));
    light->SetShadowAttenuation(in.Double(1.0));
    ren->AddLight(light);
  }
}

void Settings(Input& in, Window& w)
{
  vtkBlinnPhongPass* pass = w.Pass;
  pass->SetFrequency(static_cast<int>(in.Int(-1, 3)));
  pass->SetFalloff(static_cast<int>(in.Int(-1, 2)));
  pass->SetMinimumDistance(in.Double(1e-3));
  pass->SetAmbientOcclusionSamples(static_cast<int>(in.Int(-1, 6)));
  pass->SetAmbientOcclusionDistance(in.Double(2.0));
  w.Renderer->SetUseShadows(in.Bool());
  w.Renderer->SetAmbient(in.Double(1.0), in.Double(1.0), in.Double(1.0));
  for (vtkActor* a : { w.Actors[0].GetPointer(), w.Actors[1].GetPointer() })
  {
    a->SetVisibility(!in.OneIn(8));
    a->GetProperty()->SetSpecular(in.Double(1.0));
    a->GetProperty()->SetDiffuse(in.Double(1.0));
    a->GetProperty()->SetAmbient(in.Double(1.0));
    if (in.OneIn(4))
    {
      vtkBlinnPhongPass::SetActorSpecularPower(a, in.Double(1000.0));
    }
    if (in.OneIn(4))
    {
      a->SetScale(in.OneIn(4) ? in.Double(1e19) : in.Double(2.0));
      a->SetPosition(in.Double(), in.Double(), in.Double());
    }
  }
  vtkCamera* cam = w.Renderer->GetActiveCamera();
  const double far = in.OneIn(8) ? in.Double(1e19) : 0.0;
  cam->SetPosition(far + in.Double(2.0), in.Double(2.0), 5.0 + in.Double(2.0));
  cam->SetFocalPoint(0.0, 0.0, 0.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetParallelProjection(in.OneIn(8));
  if (in.Bool())
  {
    w.Renderer->ResetCamera();
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static Window w;
  Input in(data, size);
  for (int k = 0; k < 2; ++k)
  {
    if (in.Bool())
    {
      Mesh(in, w.Meshes[k]);
      w.Meshes[k]->Modified();
    }
  }
  Lights(in, w.Renderer);
  for (int frame = static_cast<int>(in.Int(1, 3)); frame > 0; --frame)
  {
    Settings(in, w);
    w.RenderWindow->Render();
    vtkBlinnPhongPass* p = w.Pass;
    VTKSHADING_FUZZ_CHECK(p->GetNumberOfRaysLastFrame() ==
        p->GetNumberOfPrimaryRaysLastFrame() + p->GetNumberOfShadowRaysLastFrame() +
          p->GetNumberOfAmbientOcclusionRaysLastFrame(),
      "ray counters add up");
    VTKSHADING_FUZZ_CHECK(p->GetNumberOfSkippedRaysLastFrame() >= 0, "skipped rays");
    VTKSHADING_FUZZ_CHECK(glGetError() == GL_NO_ERROR, "no GL error after a frame");
  }
  return 0;
}
