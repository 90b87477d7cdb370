// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingReference.h
 * @brief  VTK-free CPU reference renderer of the three shading frequencies: the image loop over
 *         the ray service (vtkShadingRayService.h) and the model (vtkBlinnPhongCore.h).
 *
 * The test oracle of vtkBlinnPhongPass's shading, and a renderer for machines without OpenGL.
 * One primary ray through each pixel centre (a row at a time, through the ray service's batched
 * TracePrimary) finds the triangle and its barycentrics; the colour then comes from the model:
 *
 * - Face: the model once per triangle, at its centroid, with its face normal;
 * - Vertex: the model at the triangle's three vertices with their normals, the (unclamped)
 *   radiances interpolated with the hit's barycentrics (perspective-correct, as a GPU does) and
 *   the result clamped;
 * - Fragment: normals and positions interpolated, the model at the hit point.
 *
 * Two-sided lighting as VTK's: the normals of a triangle that faces away from the eye are
 * flipped (the GPU's gl_FrontFacing), at every frequency; in Vertex mode each vertex is shaded
 * once with n and once with -n and a triangle uses the set of its facing. A zero-length
 * interpolated normal falls back to the face normal.
 *
 * Shadows and ambient occlusion (when the scene asks for them) are the ray service's visibility
 * at the shading frequency: per triangle centroid (Face), per vertex then interpolated (Vertex),
 * per pixel (Fragment). On coarse tessellations of smooth surfaces, the facets next to the shadow
 * terminator (where the interpolated normal still faces the light but the facet does not) are
 * shadowed by their neighbours; this is the geometry's own answer and is not hidden.
 *
 * Pixels whose primary ray is not finite (or outside Embree's range) get the background and are
 * counted. The background is clamped to [0, 1] (NaN: 0). An image of more than
 * kMaxReferencePixels pixels, or one that cannot be allocated, is not rendered: Render returns
 * an empty image whose Error says why.
 */
#ifndef vtkShadingReference_h
#define vtkShadingReference_h

#include "vtkBlinnPhongCore.h"
#include "vtkShadingRayService.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace vtkShadingCore
{

/// A VTK-style perspective camera (ViewAngle is the vertical angle in degrees).
struct ReferenceCamera
{
  glm::dvec3 Position{ 0.0, 0.0, 1.0 };
  glm::dvec3 FocalPoint{ 0.0 };
  glm::dvec3 ViewUp{ 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0;
};

/// The largest image Render draws: 8192 x 8192 pixels (about 1.3 GB with its id buffers).
constexpr long long kMaxReferencePixels = 8192LL * 8192LL;

/// An image with its origin at the bottom-left pixel, as VTK's.
struct ReferenceImage
{
  int Width = 0;
  int Height = 0;
  std::vector<float> RGB;        ///< 3 per pixel, clamped to [0, 1]
  std::vector<int32_t> Triangle; ///< the hit triangle (in the concatenated list), -1 for none
  std::vector<int32_t> Mesh;     ///< the hit mesh, -1 for none
  long long SkippedRays = 0;     ///< rays not traced because they were not finite
  long long Rays = 0;            ///< primary rays traced
  long long ShadowRays = 0;      ///< occlusion rays towards lights
  long long AORays = 0;          ///< occlusion rays of ambient occlusion
  std::string Error;             ///< why nothing was rendered (empty when it was)

  const float* Pixel(int i, int j) const
  {
    return &this->RGB[3 * (static_cast<size_t>(j) * this->Width + i)];
  }
  int32_t TriangleAt(int i, int j) const
  {
    return this->Triangle[static_cast<size_t>(j) * this->Width + i];
  }
};

class ReferenceRenderer
{
public:
  /// Builds the ray service's scene (call again when geometry changes); false when it cannot.
  bool SetScene(const ReferenceScene& scene) { return this->Rays.SetScene(scene); }

  /// Renders the scene as the GPU would at this frequency (an empty image with its Error set
  /// when the size is over kMaxReferencePixels or the image cannot be allocated).
  ReferenceImage Render(
    const ReferenceCamera& camera, int width, int height, ShadingFrequency frequency) const;

  /// The radiance (not clamped) of one shading point, with shadows and AO when the scene asks;
  /// its rays are added to img's counts.
  glm::dvec3 Shade(const ShadePoint& sp, const glm::dvec3& eye, ReferenceImage& img) const;

  /// The ray service it renders with (BVH, shading points, visibility).
  const RayService& GetRayService() const { return this->Rays; }
  RayService& GetRayService() { return this->Rays; }
  int GetNumberOfBVHBuilds() const { return this->Rays.GetNumberOfBVHBuilds(); }

private:
  void Trace(const ReferenceCamera& camera, ShadingFrequency frequency, ReferenceImage& img) const;
  RayService Rays;
};

} // namespace vtkShadingCore

#endif
