// SPDX-License-Identifier: BSD-3-Clause
// The four normal weightings on a coarse sphere, Phong-shaded side by side.
// Usage: WeightingSphere OUT.png
#include "ExampleCommon.h"
#include "vtkCamera.h"
#include "vtkSphereSource.h"
#include "vtkVertexNormals.h"

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s OUT.png\n", argv[0]);
    return 2;
  }
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(10);
  sphere->SetPhiResolution(7);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(640, 180);
  for (int w = vtkVertexNormals::UNIFORM; w <= vtkVertexNormals::MAX; ++w)
  {
    vtkNew<vtkVertexNormals> normals;
    normals->SetInputConnection(sphere->GetOutputPort());
    normals->SetWeighting(w);
    vtkNew<vtkRenderer> ren;
    ren->SetViewport(w / 4.0, 0.0, (w + 1) / 4.0, 1.0);
    ren->SetBackground(0.1, 0.1, 0.12);
    ren->SetAmbient(0.2, 0.2, 0.2);
    ren->AutomaticLightCreationOff();
    ren->AddActor(LitActor(normals, 0.4, 0.6, 0.9));
    AddPointLight(ren, 1.5, 2.0, 3.0, 14.0);
    UseBlinnPhong(ren, vtkBlinnPhongPass::FRAGMENT);
    vtkCamera* cam = ren->GetActiveCamera();
    cam->SetPosition(0.4, 0.3, 4.2);
    cam->SetFocalPoint(0, 0, 0);
    ren->ResetCameraClippingRange();
    window->AddRenderer(ren);
  }
  window->Render();
  return WritePNG(window, argv[1]);
}
