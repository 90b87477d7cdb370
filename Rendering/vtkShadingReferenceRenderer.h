// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkShadingReferenceRenderer
 * @brief   CPU reference image of a vtkRenderer's scene at a shading frequency.
 *
 * A thin VTK adapter over vtkShadingReference.h (Embree primary rays + vtkBlinnPhongCore.h):
 * it reads a vtkRenderer's visible lit actors (their poly data, actor matrices, vtkProperty
 * materials and point normals), its camera, lights and ambient, and renders the image that
 * vtkBlinnPhongPass must produce, without OpenGL. It is the test oracle of the render pass and a
 * renderer for machines without a display.
 *
 * Conventions (the same as vtkBlinnPhongPass):
 * - materials: Ambient x AmbientColor, Diffuse x DiffuseColor, Specular x SpecularColor,
 *   SpecularPower; the renderer's Ambient is Ia;
 * - lights: I = Intensity x DiffuseColor (diffuse term) and x SpecularColor (specular term);
 *   headlights and camera lights follow the camera; positional lights fall off as 1/r^2, or with
 *   VTK's attenuation values when FalloffToVTKAttenuation is set; spot cones as VTK's;
 * - point normals come from the active point normals (transformed by the actor's normal
 *   matrix); a mesh without them uses its face normals;
 * - polygons are fanned into triangles; strips are split; vertices and lines are ignored.
 *
 * Shadows and ambient occlusion (off by default) are evaluated at the shading frequency.
 *
 * Not supported (reported with vtkErrorMacro, the image is then empty): parallel projection.
 * Scalar colouring and textures are ignored (the property colours are used).
 */
#ifndef vtkShadingReferenceRenderer_h
#define vtkShadingReferenceRenderer_h

#include "vtkObject.h"
#include "vtkShadingEnums.h"           // for the frequency and falloff values
#include "vtkShadingRenderingModule.h" // for export macro

#include <memory> // for std::unique_ptr

class vtkImageData;
class vtkRenderer;

class VTKSHADINGRENDERING_EXPORT vtkShadingReferenceRenderer : public vtkObject
{
public:
  static vtkShadingReferenceRenderer* New();
  vtkTypeMacro(vtkShadingReferenceRenderer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Shading frequency: vtkBlinnPhongPass's FACE, VERTEX or FRAGMENT (the values of
  /// vtkShadingCore::ShadingFrequency). Default FRAGMENT.
  vtkSetClampMacro(Frequency, int, vtkShadingCore::FaceValue, vtkShadingCore::FragmentValue);
  vtkGetMacro(Frequency, int);
  void SetFrequencyToFace() { this->SetFrequency(vtkShadingCore::FaceValue); }
  void SetFrequencyToVertex() { this->SetFrequency(vtkShadingCore::VertexValue); }
  void SetFrequencyToFragment() { this->SetFrequency(vtkShadingCore::FragmentValue); }
  ///@}

  ///@{
  /// Falloff of positional lights, one of vtkBlinnPhongPass's (INVERSE_SQUARE, VTK_ATTENUATION).
  /// Default INVERSE_SQUARE (the seed's 1/r^2).
  vtkSetClampMacro(
    Falloff, int, vtkShadingCore::InverseSquareValue, vtkShadingCore::VTKAttenuationValue);
  vtkGetMacro(Falloff, int);
  ///@}

  ///@{
  /**
   * Shadows: each light's diffuse and specular terms times its visibility (Embree occlusion rays
   * from the shading point; a light's vtkLight::ShadowAttenuation scales how much its shadow
   * blocks, 0 = casts none). On when this flag or the renderer's UseShadows is set, as in
   * vtkBlinnPhongPass. Default off.
   */
  vtkSetMacro(Shadows, bool);
  vtkGetMacro(Shadows, bool);
  vtkBooleanMacro(Shadows, bool);
  ///@}

  ///@{
  /**
   * Ambient occlusion: cosine-weighted hemisphere rays per shading point (0 = off, the default)
   * and their length (<= 0: a tenth of the scene's bounding diagonal, the default). Negative
   * sample counts and non-finite distances are rejected with an error.
   */
  void SetAmbientOcclusionSamples(int n);
  vtkGetMacro(AmbientOcclusionSamples, int);
  void SetAmbientOcclusionDistance(double d);
  vtkGetMacro(AmbientOcclusionDistance, double);
  ///@}

  ///@{
  /// Rays of the last Render(): primary, shadow and ambient-occlusion rays.
  vtkGetMacro(NumberOfPrimaryRays, vtkIdType);
  vtkGetMacro(NumberOfShadowRays, vtkIdType);
  vtkGetMacro(NumberOfAmbientOcclusionRays, vtkIdType);
  ///@}

  /**
   * Renders `renderer`'s scene at width x height into `image` (unsigned char RGB, origin at the
   * bottom-left as VTK's images). Returns false (with an error) when it cannot.
   * `triangleIds`, if given, receives one int per pixel: the hit triangle, or -1.
   */
  bool Render(vtkRenderer* renderer, int width, int height, vtkImageData* image,
    vtkImageData* triangleIds = nullptr);

  /// Number of Embree scene builds since this object was created.
  vtkGetMacro(NumberOfBVHBuilds, int);

protected:
  vtkShadingReferenceRenderer();
  ~vtkShadingReferenceRenderer() override;

  int Frequency = vtkShadingCore::FragmentValue;
  int Falloff = vtkShadingCore::InverseSquareValue;
  int NumberOfBVHBuilds = 0;
  bool Shadows = false;
  int AmbientOcclusionSamples = 0;
  double AmbientOcclusionDistance = 0.0;
  vtkIdType NumberOfPrimaryRays = 0;
  vtkIdType NumberOfShadowRays = 0;
  vtkIdType NumberOfAmbientOcclusionRays = 0;

private:
  vtkShadingReferenceRenderer(const vtkShadingReferenceRenderer&) = delete;
  void operator=(const vtkShadingReferenceRenderer&) = delete;
};

#endif
