// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingReference.h
 * @brief  VTK-free CPU reference renderer of the three shading frequencies (Embree + GLM).
 *
 * The test oracle of vtkBlinnPhongPass, and a renderer for machines without OpenGL. One Embree
 * primary ray through each pixel centre finds the triangle and its barycentrics; the colour then
 * comes from vtkBlinnPhongCore.h:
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
 * Shadows and ambient occlusion (when the scene asks for them) are evaluated at the shading
 * frequency: per triangle centroid (Face), per vertex then interpolated (Vertex), per pixel
 * (Fragment). Occlusion rays start from the shading point offset along the geometric normal by a
 * bound on the point's floating-point error (as pbrt does), not a fixed epsilon; AO directions
 * come from a deterministic low-discrepancy (Hammersley) set, rotated per point by a hash of its
 * id, so images are reproducible. On coarse tessellations of smooth surfaces, the facets next to
 * the shadow terminator (where the interpolated normal still faces the light but the facet does
 * not) are shadowed by their neighbours; this is the geometry's own answer and is not hidden.
 *
 * Geometry is re-centred on its bounding-box centre in double before it goes to Embree as float,
 * with the 16 bytes of readable padding Embree needs after shared vertex buffers; hit points are
 * rebuilt in double from the barycentrics. Rays with a non-finite origin or direction are never
 * traced (Debian's Embree aborts on them); such pixels get the background and are counted.
 */
#ifndef vtkShadingReference_h
#define vtkShadingReference_h

#include "vtkBlinnPhongCore.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace vtkShadingCore
{

enum class ShadingFrequency : int
{
  Face = 0,
  Vertex = 1,
  Fragment = 2
};

/// One lit mesh in world coordinates.
struct ReferenceMesh
{
  std::vector<glm::dvec3> Points;
  std::vector<glm::dvec3> Normals; ///< unit vertex normals, one per point
  std::vector<glm::u32vec3> Triangles;
  BlinnPhongMaterial Material;
};

/// A VTK-style perspective camera (ViewAngle is the vertical angle in degrees).
struct ReferenceCamera
{
  glm::dvec3 Position{ 0.0, 0.0, 1.0 };
  glm::dvec3 FocalPoint{ 0.0 };
  glm::dvec3 ViewUp{ 0.0, 1.0, 0.0 };
  double ViewAngle = 30.0;
};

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

  const float* Pixel(int i, int j) const
  {
    return &this->RGB[3 * (static_cast<size_t>(j) * this->Width + i)];
  }
  int32_t TriangleAt(int i, int j) const
  {
    return this->Triangle[static_cast<size_t>(j) * this->Width + i];
  }
};

struct ReferenceScene
{
  std::vector<ReferenceMesh> Meshes;
  std::vector<BlinnPhongLight> Lights; ///< in world coordinates
  glm::dvec3 Ambient{ 0.0 };           ///< the scene's Ia
  glm::dvec3 Background{ 0.0 };
  BlinnPhongTerms Terms;
  double MinDistance = kDefaultMinDistance;
  /// Shadows: each light's diffuse and specular terms times its visibility (occlusion rays).
  bool Shadows = false;
  /// Ambient occlusion: cosine-weighted hemisphere rays per shading point (0 = off).
  int AOSamples = 0;
  /// Length of the AO rays; <= 0 means a tenth of the scene's bounding-box diagonal.
  double AODistance = 0.0;
};

class ReferenceRenderer
{
public:
  ReferenceRenderer();
  ~ReferenceRenderer();
  ReferenceRenderer(const ReferenceRenderer&) = delete;
  ReferenceRenderer& operator=(const ReferenceRenderer&) = delete;

  /// Builds the Embree scene of `scene`'s meshes (call again when geometry changes).
  void SetScene(const ReferenceScene& scene);

  /// Renders the scene as the GPU would at this frequency.
  ReferenceImage Render(
    const ReferenceCamera& camera, int width, int height, ShadingFrequency frequency) const;

  int GetNumberOfBVHBuilds() const { return this->BVHBuilds; }

  /// A point to shade: world position, shading and geometric normals, float error bound.
  struct ShadePoint
  {
    int32_t Mesh = 0;
    glm::dvec3 P{ 0.0 };
    glm::dvec3 N{ 0.0, 0.0, 1.0 };
    glm::dvec3 Ng{ 0.0, 0.0, 1.0 };
    glm::dvec3 Error{ 0.0 };
    uint64_t Key = 0; ///< seeds the AO rotation (reproducible per point)
  };

  /// The radiance (not clamped) of one shading point, with shadows and AO when the scene asks.
  glm::dvec3 Shade(const ShadePoint& sp, const glm::dvec3& eye, ReferenceImage& img) const;

  /**
   * Replaces the lights, the ambient and the effects of the scene given to SetScene() (its
   * `Meshes` are ignored) without rebuilding the BVH: a moving camera or headlight needs no
   * rebuild.
   */
  void SetLighting(const ReferenceScene& lighting);

  /// Rays cast by one caller (each thread keeps its own and adds them up).
  struct RayCounts
  {
    long long Primary = 0;
    long long Shadow = 0;
    long long AO = 0;
    long long Skipped = 0; ///< not traced because they were not finite
    long long Total() const { return this->Primary + this->Shadow + this->AO; }
  };

  /**
   * Number of visibility values per shading point: one per light when the scene has shadows,
   * then one for ambient occlusion when it has AO (and an ambient term); 0 when neither.
   */
  int GetVisibilityStride() const;

  /**
   * The visibility values of one shading point (GetVisibilityStride() floats): each light's
   * factor 1 - ShadowAttenuation (1 - visible), then the unoccluded ambient fraction. Exactly
   * what Shade() multiplies the terms by. Thread-safe.
   */
  void ComputeVisibility(const ShadePoint& sp, float* out, RayCounts& counts) const;

  /**
   * The same for `n` points at once, point i's values into out[i]: all their rays are built
   * first, then traced with rtcOccluded1M (Embree's stream query, several times faster than one
   * ray at a time). Thread-safe; call it on blocks of a few hundred points per thread.
   */
  void ComputeVisibility(
    const ShadePoint* points, float* const* out, size_t n, RayCounts& counts) const;

  /**
   * The shading points of Render() at each frequency, for renderers that shade elsewhere (the
   * GPU pass) but need the same visibility:
   * - Face: triangle `global` (in the concatenated list) at its centroid, its face normal turned
   *   towards `eye`;
   * - Vertex: vertex `vertex` of mesh `mesh`, with its normal (`back`: negated), the set a
   *   triangle facing away from the eye uses; a zero normal falls back to `fallback`;
   * - Fragment: see FragmentShadePoints().
   */
  ShadePoint FaceShadePoint(int32_t global, const glm::dvec3& eye) const;
  ShadePoint VertexShadePoint(
    int32_t mesh, uint32_t vertex, bool back, const glm::dvec3& fallback) const;

  /// One occlusion ray as ComputeVisibility casts it (re-centred frame, see GetCenter()).
  struct OcclusionRay
  {
    float Origin[3];
    float Direction[3];
    float TFar;
    int32_t Slot; ///< the light's index, -1 for an AO ray
  };

  /**
   * Appends the finite occlusion rays of one shading point, in ComputeVisibility's order (the
   * lights, then AO), for benchmarks and tests that trace them elsewhere; non-finite ones are
   * counted in counts.Skipped.
   */
  void OcclusionRays(
    const ShadePoint& sp, std::vector<OcclusionRay>& rays, RayCounts& counts) const;

  /// The point world coordinates are re-centred on (the bounding-box centre of the scene).
  glm::dvec3 GetCenter() const;

  /**
   * The Fragment shading points of `n` primary rays (origins and unit directions in world
   * coordinates), traced at once with rtcIntersect1M: the hit point with the normal interpolated
   * and turned towards the ray's origin (the eye). hit[i] is 1 where ray i hit (and is finite)
   * and points[i] is then its shading point; keys[i] seeds its AO rotation (Render() uses the
   * pixel index).
   */
  void FragmentShadePoints(const glm::dvec3* origins, const glm::dvec3* directions,
    const uint64_t* keys, size_t n, ShadePoint* points, unsigned char* hit,
    RayCounts& counts) const;

  /// Triangles in the concatenated list, the first one of each mesh, and a triangle's vertex
  /// ids (in its mesh).
  int32_t GetNumberOfTriangles() const;
  int32_t GetFirstTriangle(int32_t mesh) const;
  std::array<uint32_t, 3> TriangleVertices(int32_t global) const;
  /// The AO key of a vertex shading point as Render() makes it.
  uint64_t VertexKey(int32_t mesh, uint32_t vertex, bool back) const;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  int BVHBuilds = 0;
};

} // namespace vtkShadingCore

#endif
