// SPDX-License-Identifier: BSD-3-Clause
// A point light near a large plane (1/r^2 falloff) and a box casting a shadow, rendered by the CPU
// reference renderer with Embree shadow rays (no display needed).
// Usage: FalloffShadows OUT.png
#include "ExampleCommon.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkPlaneSource.h"
#include "vtkShadingReferenceRenderer.h"
#include "vtkVertexNormals.h"

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s OUT.png\n", argv[0]);
    return 2;
  }
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-6, -6, 0);
  plane->SetPoint1(6, -6, 0);
  plane->SetPoint2(-6, 6, 0);
  plane->SetResolution(24, 24);
  vtkNew<vtkCubeSource> box;
  box->SetBounds(-0.5, 0.5, 0.8, 1.8, 0.0, 1.0);
  vtkNew<vtkRenderer> ren;
  ren->SetAmbient(0.15, 0.15, 0.15);
  for (vtkAlgorithm* source :
    { static_cast<vtkAlgorithm*>(plane), static_cast<vtkAlgorithm*>(box) })
  {
    vtkNew<vtkVertexNormals> normals;
    normals->SetInputConnection(source->GetOutputPort());
    ren->AddActor(LitActor(normals, 1.0, 1.0, 1.0));
  }
  AddPointLight(ren, 0.0, -0.5, 1.2, 0.8);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(0, -9, 7);
  cam->SetFocalPoint(0, 0.5, 0);
  cam->SetViewUp(0, 0, 1);
  vtkNew<vtkShadingReferenceRenderer> reference;
  reference->ShadowsOn();
  vtkNew<vtkImageData> image;
  if (!reference->Render(ren, 400, 300, image))
  {
    return 1;
  }
  std::printf("rays: %lld primary, %lld shadow\n",
    static_cast<long long>(reference->GetNumberOfPrimaryRays()),
    static_cast<long long>(reference->GetNumberOfShadowRays()));
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(argv[1]);
  writer->SetInputData(image);
  writer->Write();
  std::printf("wrote %s\n", argv[1]);
  return 0;
}
