// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingReferenceRenderer.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkAlgorithm.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkIntArray.h"
#include "vtkMapper.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShadingReference.h"
#include "vtkShadingSceneReader.h"
#include "vtkShadingSettingChecks.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>

vtkStandardNewMacro(vtkShadingReferenceRenderer);

namespace
{
using glm::dvec3;

dvec3 V3(const double v[3])
{
  return { v[0], v[1], v[2] };
}

}

//------------------------------------------------------------------------------
vtkShadingReferenceRenderer::vtkShadingReferenceRenderer() = default;
vtkShadingReferenceRenderer::~vtkShadingReferenceRenderer() = default;

//------------------------------------------------------------------------------
void vtkShadingReferenceRenderer::SetAmbientOcclusionSamples(int n)
{
  vtkShadingSettings::Set(this, vtkShadingSettings::ValidCount(this, "AmbientOcclusionSamples", n),
    this->AmbientOcclusionSamples, n);
}

//------------------------------------------------------------------------------
void vtkShadingReferenceRenderer::SetAmbientOcclusionDistance(double d)
{
  vtkShadingSettings::Set(this,
    vtkShadingSettings::ValidFinite(this, "AmbientOcclusionDistance", d),
    this->AmbientOcclusionDistance, d);
}

//------------------------------------------------------------------------------
bool vtkShadingReferenceRenderer::Render(
  vtkRenderer* ren, int width, int height, vtkImageData* image, vtkImageData* triangleIds)
{
  if (!ren || !image || width <= 0 || height <= 0)
  {
    vtkErrorMacro(<< "Render needs a renderer, an output image and a positive size (got " << width
                  << " x " << height << ").");
    return false;
  }
  vtkCamera* cam = ren->GetActiveCamera();
  if (cam->GetParallelProjection())
  {
    vtkErrorMacro(<< "Parallel projection is not supported by the reference renderer.");
    return false;
  }
  vtkShadingCore::ReferenceScene scene;
  std::vector<vtkShadingScene::SceneMesh> sources = vtkShadingScene::Meshes(ren);
  vtkShadingScene::ReferenceMeshes(sources, scene.Meshes);
  scene.Ambient = V3(ren->GetAmbient());
  scene.Shadows = this->Shadows || ren->GetUseShadows();
  scene.AOSamples = this->AmbientOcclusionSamples;
  scene.AODistance = this->AmbientOcclusionDistance;
  scene.Background = V3(ren->GetBackground());

  const vtkShadingCore::Falloff falloff = static_cast<vtkShadingCore::Falloff>(this->Falloff);
  for (const vtkShadingScene::SceneLight& sl : vtkShadingScene::Lights(ren, falloff))
  {
    scene.Lights.push_back(sl.Light);
  }

  vtkShadingCore::ReferenceRenderer renderer;
  renderer.GetRayService().SetErrorHandler(
    [this](const std::string& message) { vtkErrorMacro(<< message); });
  if (!renderer.SetScene(scene))
  {
    vtkErrorMacro(<< "The ray-traced scene could not be built.");
    return false;
  }
  ++this->NumberOfBVHBuilds;
  vtkShadingCore::ReferenceCamera rc;
  rc.Position = V3(cam->GetPosition());
  rc.FocalPoint = V3(cam->GetFocalPoint());
  rc.ViewUp = V3(cam->GetViewUp());
  rc.ViewAngle = cam->GetViewAngle();
  const vtkShadingCore::ReferenceImage img = renderer.Render(
    rc, width, height, static_cast<vtkShadingCore::ShadingFrequency>(this->Frequency));

  if (!img.Error.empty())
  {
    vtkErrorMacro(<< "Cannot render: " << img.Error << ".");
    return false;
  }
  this->NumberOfPrimaryRays = img.Rays;
  this->NumberOfShadowRays = img.ShadowRays;
  this->NumberOfAmbientOcclusionRays = img.AORays;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  unsigned char* px = static_cast<unsigned char*>(image->GetScalarPointer());
  if (!px)
  {
    vtkErrorMacro(<< "Cannot allocate the " << width << " x " << height << " output image.");
    return false;
  }
  const size_t n = static_cast<size_t>(width) * height;
  for (size_t i = 0; i < 3 * n; ++i)
  {
    // Round to the nearest 8-bit value as a framebuffer does.
    px[i] = static_cast<unsigned char>(std::lround(img.RGB[i] * 255.0f));
  }
  if (triangleIds)
  {
    triangleIds->SetDimensions(width, height, 1);
    triangleIds->AllocateScalars(VTK_INT, 1);
    int* ids = static_cast<int*>(triangleIds->GetScalarPointer());
    for (size_t i = 0; i < n; ++i)
    {
      ids[i] = img.Triangle[i];
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkShadingReferenceRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Frequency: " << vtkShadingCore::FrequencyName(this->Frequency) << "\n";
  os << indent << "Falloff: "
     << (this->Falloff == static_cast<int>(vtkShadingCore::Falloff::VTKAttenuation)
            ? "VTKAttenuation"
            : "InverseSquare")
     << "\n";
  os << indent << "NumberOfBVHBuilds: " << this->NumberOfBVHBuilds << "\n";
  os << indent << "Shadows: " << (this->Shadows ? "On" : "Off") << "\n";
  os << indent << "AmbientOcclusionSamples: " << this->AmbientOcclusionSamples << "\n";
  os << indent << "AmbientOcclusionDistance: " << this->AmbientOcclusionDistance << "\n";
}
