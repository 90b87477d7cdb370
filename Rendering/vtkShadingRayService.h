// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingRayService.h
 * @brief  VTK-free ray service of vtkShading (Embree + GLM): the BVH of a scene's triangles, its
 *         shading points at each frequency, batched primary rays and batched visibility (shadow
 *         and ambient-occlusion rays).
 *
 * The one place that talks to Embree. vtkBlinnPhongPass's visibility stage and the CPU reference
 * renderer (vtkShadingReference.h, which is only its image loop) both use it, so the GPU and the
 * CPU see the same visibility. The tests check it against a brute-force visibility that shares
 * no code with it (Testing/Cxx/TestShadowsBruteForce.cxx).
 *
 * - Geometry is re-centred on its bounding-box centre in double before it goes to Embree as
 *   float, with the 16 bytes of readable padding Embree needs after shared vertex buffers; hit
 *   points are rebuilt in double from the barycentrics.
 * - Occlusion rays start from the shading point offset along the geometric normal by a bound on
 *   the point's floating-point error (vtkShadingFloat.h), not a fixed epsilon.
 * - AO directions are cosine-weighted, from a Hammersley set rotated per point by a hash of its
 *   key (vtkShadingSampling.h), so images are reproducible.
 * - A ray with a non-finite origin, direction or extent is never handed to Embree (Debian's
 *   Embree aborts on them); it is counted as skipped and its point stays unshadowed.
 * - Embree's errors go to the error handler (SetErrorHandler; the VTK classes turn them into
 *   vtkErrorMacro); a scene that cannot be built leaves the service without a scene.
 */
#ifndef vtkShadingRayService_h
#define vtkShadingRayService_h

#include "vtkBlinnPhongCore.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vtkShadingCore
{

/// One lit mesh in world coordinates.
struct ReferenceMesh
{
  std::vector<glm::dvec3> Points;
  std::vector<glm::dvec3> Normals; ///< unit vertex normals, one per point (zero: face normal)
  std::vector<glm::u32vec3> Triangles;
  BlinnPhongMaterial Material;
  /// As an occluder: 1 blocks; a < 1 transmits 1 - a of a shadow or AO ray at each crossing.
  double Opacity = 1.0;
};

/// The meshes, lights, ambient and effects of a scene.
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

/// A point to shade: world position, shading and geometric normals, float error bound.
struct ShadePoint
{
  int32_t Mesh = 0;
  glm::dvec3 P{ 0.0 };
  glm::dvec3 N{ 0.0, 0.0, 1.0 };
  glm::dvec3 Ng{ 0.0, 0.0, 1.0 };
  glm::dvec3 Error{ 0.0 };
  uint64_t Key = 0; ///< seeds the AO rotation (reproducible per point)
  /// The triangle (in the concatenated list) the point lies on, for shadow culling; -1 for a
  /// point that is not on one triangle (a vertex).
  int32_t Triangle = -1;
  /// The cell of that triangle the point lies in (vtkShadingShadowCulling.h); -1: unknown.
  int32_t Cell = -1;
};

/// Rays cast by one caller (each thread keeps its own and adds them up).
struct RayCounts
{
  long long Primary = 0;
  long long Shadow = 0;
  long long AO = 0;
  long long Skipped = 0; ///< not traced because they were not finite
  long long Culled = 0;  ///< shadow rays not cast: shadow culling proved their outcome
  long long Umbra = 0;   ///< of Culled, those it proved blocked (the rest: unblocked)
  long long Total() const { return this->Primary + this->Shadow + this->AO; }
  RayCounts& operator+=(const RayCounts& o)
  {
    this->Primary += o.Primary;
    this->Shadow += o.Shadow;
    this->AO += o.AO;
    this->Skipped += o.Skipped;
    this->Culled += o.Culled;
    this->Umbra += o.Umbra;
    return *this;
  }
};

/// Where a primary ray hit: the mesh (-1: no hit), its triangle and barycentrics.
struct PrimaryHit
{
  int32_t Mesh = -1;
  uint32_t Triangle = 0;
  double B[3] = { 0.0, 0.0, 0.0 };
};

/// One occlusion ray as ComputeVisibility casts it (re-centred frame, see GetCenter()).
struct OcclusionRay
{
  float Origin[3];
  float Direction[3];
  float TFar;
  int32_t Slot; ///< the light's index, -1 for an AO ray
};

class RayService
{
public:
  RayService();
  ~RayService();
  RayService(const RayService&) = delete;
  RayService& operator=(const RayService&) = delete;

  /// Receives Embree's errors and the service's own (default: none, the error is dropped).
  using ErrorHandler = std::function<void(const std::string&)>;
  void SetErrorHandler(ErrorHandler handler);

  /**
   * Builds the BVH of `scene`'s meshes and takes its lighting and effects. Returns false (and
   * reports through the error handler) when Embree cannot build it; the service then has no
   * scene: every query finds nothing and casts no ray.
   */
  bool SetScene(const ReferenceScene& scene);
  /// Replaces the lights, ambient and effects (`lighting.Meshes` is ignored); no BVH rebuild.
  void SetLighting(const ReferenceScene& lighting);
  const ReferenceScene& GetScene() const;
  bool HasScene() const;
  int GetNumberOfBVHBuilds() const { return this->BVHBuilds; }

  ///@{
  /**
   * The shading points at each frequency:
   * - Face: triangle `global` (in the concatenated list) at its centroid, its face normal turned
   *   towards `eye`;
   * - Vertex: vertex `vertex` of mesh `mesh`, with its normal (`back`: negated), the set a
   *   triangle facing away from the eye uses; a zero normal falls back to `fallback`;
   * - Fragment: the point of a primary hit, the normal interpolated and turned towards `eye`.
   */
  ShadePoint FaceShadePoint(int32_t global, const glm::dvec3& eye) const;
  ShadePoint VertexShadePoint(
    int32_t mesh, uint32_t vertex, bool back, const glm::dvec3& fallback) const;
  ShadePoint FragmentShadePoint(const PrimaryHit& hit, const glm::dvec3& eye, uint64_t key) const;
  ///@}

  /// Whether `eye` sees triangle `global`'s back at its centroid: FaceShadePoint(global, eye)'s
  /// N is then -Ng (the same arithmetic, without building the point; for per-frame side tests).
  /// After PrepareFacing() (once per scene; not thread-safe) it reads each triangle's centroid
  /// and face normal from a table (48 bytes a triangle, until the next SetScene) instead of
  /// computing them, as FragmentShadePoint reads the normal.
  bool FacesAway(int32_t global, const glm::dvec3& eye) const;
  void PrepareFacing();

  /**
   * The primary hit of a ray (world origin, unit direction) on triangle `global`, known to be
   * the surface there (the rasterizer's triangle at a pixel): the barycentrics where the ray
   * meets the triangle's plane, computed in double on the re-centred corners and clamped onto
   * the triangle (a pixel centre a rounding error outside it). No Embree traversal, so the point
   * FragmentShadePoint rebuilds from it has the same error bound as a traced hit. Mesh is -1 for
   * an id out of range or a ray that is not finite; a ray in the triangle's plane gets its
   * centroid.
   */
  PrimaryHit HitOnTriangle(
    int32_t global, const glm::dvec3& origin, const glm::dvec3& direction) const;

  /// Which meshes a primary ray may hit (TracePrimary's `layer`; a mesh index: that mesh only).
  static constexpr int32_t AllMeshes = -1;
  static constexpr int32_t OpaqueMeshes = -2; ///< those with Opacity 1

  /**
   * `n` primary rays (origins and unit directions in world coordinates) traced at once with
   * rtcIntersect1M: hits[i].Mesh is -1 where ray i missed or was not finite (skipped). With
   * translucent meshes in the scene, `layer` restricts what the rays hit (an intersection filter
   * on every mesh of such scenes only); AllMeshes otherwise.
   */
  void TracePrimary(const glm::dvec3* origins, const glm::dvec3* directions, size_t n,
    PrimaryHit* hits, RayCounts& counts, int32_t layer = AllMeshes) const;

  /**
   * Number of visibility values per shading point: one per light when the scene has shadows,
   * then one for ambient occlusion when it has AO (and an ambient term); 0 when neither.
   */
  int GetVisibilityStride() const;

  /**
   * The visibility values of `n` points, point i's GetVisibilityStride() floats into out[i]:
   * each light's factor 1 - ShadowAttenuation (1 - visible), then the unoccluded ambient
   * fraction. All their rays are built first, then traced with rtcOccluded1M. Thread-safe; call
   * it on blocks of a few hundred points per thread.
   *
   * Translucent occluders (ReferenceMesh::Opacity a < 1) transmit: a ray that crosses surfaces
   * of opacities a1, a2, ... carries T = prod(1 - ai) (each crossing counts, so a closed
   * translucent box crossed through passes (1 - a)^2), and its value is 1 - ShadowAttenuation
   * (1 - T) for a light, T for an AO ray. This is an occlusion filter function on the translucent
   * geometries only (HasTransmission()); a scene without them keeps the plain occlusion query.
   */
  void ComputeVisibility(
    const ShadePoint* points, float* const* out, size_t n, RayCounts& counts) const;

  /**
   * Appends the finite occlusion rays of one shading point, in ComputeVisibility's order (the
   * lights, then AO), for benchmarks and tests that trace them elsewhere.
   */
  void OcclusionRays(
    const ShadePoint& sp, std::vector<OcclusionRay>& rays, RayCounts& counts) const;

  ///@{
  /**
   * Shadow culling (vtkShadingShadowCulling.h): the (triangle, light) pairs whose shadow rays no
   * triangle of the scene can block. ComputeVisibility casts no shadow ray from a point on such
   * a triangle (ShadePoint::Triangle) towards such a light: its value is 1, as the ray would
   * have found, and RayCounts::Culled counts it. Conversely, the cells of triangles whose every
   * ray towards a light crosses an opaque closed mesh (a ball inside it, ShadowCulling::
   * ClassifyBlocked) cast no ray either: their value is the blocked one, as the ray would have
   * found (RayCounts::Umbra counts them, among the culled). It depends only on the geometry,
   * the meshes' opacities and the lights' positions, directions and shadow casting, so it is
   * kept until SetScene, or a SetLighting that changes those (IsShadowCullingStale()).
   * - PrepareShadowCulling() (not thread-safe): after a new scene, builds the culling hierarchy;
   *   forgets the pairs of other lights. Returns false when there is nothing to cull (no
   *   shadows, no scene).
   * - CullShadows(begin, end): classifies triangles [begin, end); thread-safe for disjoint
   *   ranges (the VTK side runs it with vtkSMPTools). Until a triangle is classified its rays
   *   are cast, so any partial state is exact.
   * - CullAllShadows(): both, serially (the CPU reference and tests).
   * - ReleaseShadowCulling(): forgets it all (every shadow ray is cast again).
   * - IsShadowFree(t): every light that casts shadows reaches every point of t unblocked (its
   *   points need no shadow ray at all); GetShadowFreeCells()[t] says so per cell of t
   *   (ShadowCulling::Cell of a point's barycentrics).
   */
  bool IsShadowCullingStale() const;
  bool PrepareShadowCulling();
  void CullShadows(int32_t begin, int32_t end) const;
  void CullAllShadows();
  void ReleaseShadowCulling();
  bool IsShadowFree(int32_t global) const;
  ///@{
  /**
   * Back faces that no ray from an eye can reach first, which the rasterizer's triangle-id pass
   * may skip. PrepareBackFaces() (not thread-safe; needs PrepareFacing()) finds, once per
   * scene, the meshes that are closed, coherently oriented and star-shaped around a point
   * inside them (ShadowCulling::Ball::Outward). BackFaceSide(mesh, eye): +1 or -1 (the
   * orientation of its outward normals) for such a mesh and an `eye` outside its box, else 0.
   * HiddenFromEye(global, eye, side): the triangle faces away from `eye` by more than
   * HiddenFaces::Margin of the distance (one seen nearly edge-on is kept: the rasterizer may
   * round it either way). Both are vtkShadingHiddenFaces.h's tests, which the main pass shares.
   */
  void PrepareBackFaces();
  int BackFaceSide(int32_t mesh, const glm::dvec3& eye) const;
  bool HiddenFromEye(int32_t global, const glm::dvec3& eye, int side) const;
  ///@}
  /**
   * At Fragment without AO, where shadow culling decides every light at the cell of `hit`
   * (unblocked, or in an umbra): writes the point's shadow values into `out` and adds to
   * `counts` bitwise what ComputeVisibility does for FragmentShadePoint(hit, eye, ...), without
   * the point's error bound or any ray. Returns false, writing nothing, where it does not; the
   * caller builds the point then.
   */
  bool DecidedShadows(
    const PrimaryHit& hit, const glm::dvec3& eye, float* out, RayCounts& counts) const;
  /// IsShadowFree's table: per triangle, the mask of its shadow-free cells (null: none yet).
  const uint32_t* GetShadowFreeCells() const;
  int GetNumberOfShadowCullings() const; ///< PrepareShadowCulling calls that classified anew
  size_t GetShadowCullingMemory() const;
  ///@}

  /// Whether some mesh of the scene has an opacity below 1 (its occlusion rays transmit).
  bool HasTransmission() const;

  /// The point world coordinates are re-centred on (the bounding-box centre of the scene).
  glm::dvec3 GetCenter() const;

  /// Triangles in the concatenated list, the first one of each mesh, a triangle's vertex ids (in
  /// its mesh). (Shading points' AO keys come from their positions: PositionKey.)
  int32_t GetNumberOfTriangles() const;
  int32_t GetFirstTriangle(int32_t mesh) const;
  int32_t GetEndTriangle(int32_t mesh) const; ///< one past the mesh's last triangle
  std::array<uint32_t, 3> TriangleVertices(int32_t global) const;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
  int BVHBuilds = 0;
};

/// Flips n to face the eye (VTK's two-sided lighting) when `facing` points away from it.
inline glm::dvec3 TowardEye(
  const glm::dvec3& n, const glm::dvec3& facing, const glm::dvec3& p, const glm::dvec3& eye)
{
  return glm::dot(facing, eye - p) < 0.0 ? -n : n;
}

/// The unit face normal of triangle t of mesh m (+z for a degenerate one).
glm::dvec3 FaceNormal(const ReferenceMesh& m, const glm::u32vec3& t);

} // namespace vtkShadingCore

#endif
