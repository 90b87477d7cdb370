// SPDX-License-Identifier: BSD-3-Clause
// Offscreen scenes, pixel read-back and the CPU model (vtkBlinnPhongCore.h) for the GPU tests of
// vtkBlinnPhongPass.
#ifndef vtkBlinnPhongPassTestScene_h
#define vtkBlinnPhongPassTestScene_h

#include "vtkBlinnPhongCore.h"
#include "vtkBlinnPhongPass.h"
#include "vtkShadingFloat.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace vtkBlinnPhongTest
{

/// An RGBA image read back from a render window (rows bottom-up, as OpenGL).
struct Image
{
  int W = 0;
  int H = 0;
  std::vector<unsigned char> RGBA;
  const unsigned char* At(int i, int j) const { return &this->RGBA[4 * (j * this->W + i)]; }
  glm::dvec3 Color(int i, int j) const
  {
    const unsigned char* p = this->At(i, j);
    return glm::dvec3(p[0], p[1], p[2]) / 255.0;
  }
  bool IsBackground(int i, int j) const
  {
    const unsigned char* p = this->At(i, j);
    return p[0] == 0 && p[1] == 0 && p[2] == 0;
  }
};

/// Mean absolute difference (0..1 units, over RGB) over the pixels that are foreground in either.
inline double MeanAbsDiff(const Image& a, const Image& b)
{
  double sum = 0.0;
  long n = 0;
  for (int j = 0; j < a.H; ++j)
  {
    for (int i = 0; i < a.W; ++i)
    {
      if (a.IsBackground(i, j) && b.IsBackground(i, j))
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        sum += std::abs(int(a.At(i, j)[k]) - int(b.At(i, j)[k])) / 255.0;
      }
      n += 3;
    }
  }
  return n ? sum / n : 0.0;
}

/// An offscreen window with one renderer and a vtkBlinnPhongPass (delegate: vtkRenderStepsPass).
class Scene
{
public:
  explicit Scene(int w = 200, int h = 200)
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(w, h);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    this->Renderer->AutomaticLightCreationOff();
    vtkNew<vtkRenderStepsPass> steps;
    this->Pass->SetDelegatePass(steps);
    this->UsePass(true);
  }

  void UsePass(bool on) { this->Renderer->SetPass(on ? this->Pass.GetPointer() : nullptr); }

  /// Camera at `eye` looking at `focal` (view up +y), 30 degree view angle.
  void LookAt(const glm::dvec3& eye, const glm::dvec3& focal, bool parallel = false,
    double parallelScale = 1.6)
  {
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    cam->SetPosition(eye.x, eye.y, eye.z);
    cam->SetFocalPoint(focal.x, focal.y, focal.z);
    cam->SetViewUp(0.0, 1.0, 0.0);
    cam->SetViewAngle(30.0);
    cam->SetParallelProjection(parallel);
    cam->SetParallelScale(parallelScale);
    const double d = glm::length(eye - focal);
    cam->SetClippingRange(d * 0.01, d * 10.0 + 10.0);
  }

  vtkLight* AddLight(const glm::dvec3& position, bool positional, double intensity,
    const glm::dvec3& diffuse = glm::dvec3(1.0), const glm::dvec3& specular = glm::dvec3(1.0),
    const glm::dvec3& focal = glm::dvec3(0.0))
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(position.x, position.y, position.z);
    light->SetFocalPoint(focal.x, focal.y, focal.z);
    light->SetPositional(positional);
    light->SetConeAngle(180.0);
    light->SetIntensity(intensity);
    light->SetDiffuseColor(diffuse.x, diffuse.y, diffuse.z);
    light->SetSpecularColor(specular.x, specular.y, specular.z);
    this->Renderer->AddLight(light);
    return light;
  }

  Image Render()
  {
    this->Window->Render();
    const int* size = this->Window->GetSize();
    Image img;
    img.W = size[0];
    img.H = size[1];
    unsigned char* data = this->Window->GetRGBACharPixelData(0, 0, img.W - 1, img.H - 1, 0);
    img.RGBA.assign(data, data + 4 * img.W * img.H);
    delete[] data;
    return img;
  }

  /// The world point on the plane z = planeZ seen through the centre of pixel (i, j).
  glm::dvec3 Unproject(int i, int j, double planeZ)
  {
    const int* size = this->Window->GetSize();
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    vtkMatrix4x4* m =
      cam->GetCompositeProjectionTransformMatrix(double(size[0]) / size[1], -1.0, 1.0);
    vtkNew<vtkMatrix4x4> inv;
    vtkMatrix4x4::Invert(m, inv);
    const double xn = 2.0 * (i + 0.5) / size[0] - 1.0;
    const double yn = 2.0 * (j + 0.5) / size[1] - 1.0;
    double a[4] = { xn, yn, -1.0, 1.0 }, b[4] = { xn, yn, 1.0, 1.0 };
    double wa[4], wb[4];
    inv->MultiplyPoint(a, wa);
    inv->MultiplyPoint(b, wb);
    const glm::dvec3 pa(wa[0] / wa[3], wa[1] / wa[3], wa[2] / wa[3]);
    const glm::dvec3 pb(wb[0] / wb[3], wb[1] / wb[3], wb[2] / wb[3]);
    const double t = (planeZ - pa.z) / (pb.z - pa.z);
    return pa + t * (pb - pa);
  }

  /// The radiance the model gives at world point p with normal n for `actor` (clamped).
  glm::dvec3 Model(vtkActor* actor, const glm::dvec3& p, const glm::dvec3& n)
  {
    vtkProperty* pr = actor->GetProperty();
    vtkShadingCore::BlinnPhongMaterial m;
    m.Ambient = pr->GetAmbient() * glm::make_vec3(pr->GetAmbientColor());
    m.Diffuse = pr->GetDiffuse() * glm::make_vec3(pr->GetDiffuseColor());
    m.Specular = pr->GetSpecular() * glm::make_vec3(pr->GetSpecularColor());
    m.Power = pr->GetSpecularPower();
    vtkInformation* keys = actor->GetPropertyKeys();
    if (keys && keys->Has(vtkBlinnPhongPass::SPECULAR_POWER()))
    {
      m.Power = keys->Get(vtkBlinnPhongPass::SPECULAR_POWER());
    }
    std::vector<vtkShadingCore::BlinnPhongLight> lights;
    vtkLightCollection* lc = this->Renderer->GetLights();
    lc->InitTraversal();
    while (vtkLight* l = lc->GetNextItem())
    {
      if (!l->GetSwitch())
      {
        continue;
      }
      vtkShadingCore::BlinnPhongLight bl;
      bl.Positional = l->GetPositional() != 0;
      bl.Position = glm::make_vec3(l->GetPosition());
      bl.ToLight = glm::normalize(bl.Position - glm::make_vec3(l->GetFocalPoint()));
      bl.DiffuseI = l->GetIntensity() * glm::make_vec3(l->GetDiffuseColor());
      bl.SpecularI = l->GetIntensity() * glm::make_vec3(l->GetSpecularColor());
      bl.Mode = this->Pass->GetFalloff() == vtkBlinnPhongPass::INVERSE_SQUARE
        ? vtkShadingCore::Falloff::InverseSquare
        : vtkShadingCore::Falloff::VTKAttenuation;
      bl.Attenuation = glm::make_vec3(l->GetAttenuationValues());
      bl.Spot = bl.Positional && l->GetConeAngle() < 90.0;
      bl.CosCone = std::cos(vtkShadingCore::Radians(l->GetConeAngle()));
      bl.SpotExponent = l->GetExponent();
      bl.SpotDirection = -bl.ToLight;
      lights.push_back(bl);
    }
    vtkCamera* cam = this->Renderer->GetActiveCamera();
    glm::dvec3 eye = glm::make_vec3(cam->GetPosition());
    if (cam->GetParallelProjection())
    {
      eye = p +
        (eye - glm::make_vec3(cam->GetFocalPoint())) /
          glm::length(eye - glm::make_vec3(cam->GetFocalPoint())) * 1000.0;
    }
    const glm::dvec3 ia = glm::make_vec3(this->Renderer->GetAmbient());
    return vtkShadingCore::Clamp01(vtkShadingCore::BlinnPhong(p, n, eye, m, lights, ia,
      vtkShadingCore::BlinnPhongTerms(), this->Pass->GetMinimumDistance()));
  }

  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkBlinnPhongPass> Pass;
};

/// A square [c-h, c+h]^2 at height c.z, two triangles, point normals (0,0,normalZ).
inline vtkSmartPointer<vtkPolyData> MakeSquare(
  const glm::dvec3& c, double h, double normalZ = 1.0, int resolution = 1)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOutputPointsPrecision(1); // double
  plane->SetOrigin(c.x - h, c.y - h, c.z);
  plane->SetPoint1(c.x + h, c.y - h, c.z);
  plane->SetPoint2(c.x - h, c.y + h, c.z);
  plane->SetResolution(resolution, resolution);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(plane->GetOutputPort());
  tri->Update();
  vtkSmartPointer<vtkPolyData> out = tri->GetOutput();
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  for (vtkIdType k = 0; k < normals->GetNumberOfTuples(); ++k)
  {
    normals->SetTuple3(k, 0.0, 0.0, normalZ);
  }
  out->GetPointData()->RemoveArray("TextureCoordinates");
  return out;
}

inline vtkSmartPointer<vtkActor> MakeActor(vtkPolyData* pd)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(pd);
  mapper->ScalarVisibilityOff();
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

} // namespace vtkBlinnPhongTest

#endif
