// SPDX-License-Identifier: BSD-3-Clause
// The bunny at the three shading frequencies side by side.
// Usage: FrequenciesBunny BUNNY.ply OUT.png
#include "ExampleCommon.h"
#include "vtkCamera.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkVertexNormals.h"

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: %s BUNNY.ply OUT.png\n", argv[0]);
    return 2;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkVertexNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  normals->SetWeightingToAngle();
  normals->Update();
  if (normals->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::fprintf(stderr, "FrequenciesBunny: could not read a mesh from %s\n", argv[1]);
    return 1;
  }
  double c[3];
  normals->GetOutput()->GetCenter(c);
  const double size = normals->GetOutput()->GetLength();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(600, 220);
  const int frequencies[3] = { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX,
    vtkBlinnPhongPass::FRAGMENT };
  for (int k = 0; k < 3; ++k)
  {
    vtkNew<vtkRenderer> ren;
    ren->SetViewport(k / 3.0, 0.0, (k + 1) / 3.0, 1.0);
    ren->SetBackground(0.1, 0.1, 0.12);
    ren->SetAmbient(0.3, 0.3, 0.3);
    ren->AutomaticLightCreationOff();
    ren->AddActor(LitActor(normals, 0.85, 0.6, 0.4));
    AddPointLight(ren, c[0] + size, c[1] + size, c[2] + 2 * size, 5.0 * size * size);
    UseBlinnPhong(ren, frequencies[k]);
    vtkCamera* cam = ren->GetActiveCamera();
    cam->SetFocalPoint(c);
    cam->SetPosition(c[0], c[1], c[2] + 1.8 * size);
    ren->ResetCameraClippingRange();
    window->AddRenderer(ren);
  }
  window->Render();
  return WritePNG(window, argv[2]);
}
