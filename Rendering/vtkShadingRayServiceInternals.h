// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingRayServiceInternals.h
 * @brief  The ray service's state (Embree device and scene, the re-centred scene, the
 *         concatenated triangle list), shared by its source files. Private to the core.
 */
#ifndef vtkShadingRayServiceInternals_h
#define vtkShadingRayServiceInternals_h

#include "vtkShadingFloat.h"
#include "vtkShadingRayService.h"
#include "vtkShadingShadowCulling.h"
#include "vtkShadingTestHooks.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

namespace vtkShadingCore
{

/// Whether a row of cull masks (Unblocked or Umbra, one per light) decides light li at `cell`.
inline bool CellCovered(const uint32_t* masks, size_t li, int cell)
{
  return masks &&
    (masks[li] == ShadowCulling::AllCells ||
      (cell >= 0 && cell < 32 && ShadowCulling::Covers(masks[li], cell)));
}

/// A light's visibility value from its ray's transmission (0: blocked; 1: unblocked).
inline float ShadowValue(float blocked, float passed)
{
  return 1.0f - (1.0f - blocked) * (1.0f - passed);
}

/// A light's factor where its shadow ray is blocked: 1 - ShadowAttenuation.
inline float BlockedFactor(const BlinnPhongLight& light)
{
  return static_cast<float>(1.0 - std::min(1.0, light.ShadowAttenuation));
}

/// Whether a point (p, shading normal n) needs a shadow ray towards `light`: it casts shadows,
/// reaches p and lights it (n.l > 0). Then `l` is the ray's unit direction and `tfar` its extent
/// (just short of a positional light; to infinity towards a directional one).
inline bool NeedsShadowRay(const BlinnPhongLight& light, const glm::dvec3& p, const glm::dvec3& n,
  double minDistance, glm::dvec3& l, double& tfar)
{
  double atten, r;
  if (!(light.ShadowAttenuation > 0.0) || !LightGeometry(light, p, minDistance, l, atten, &r) ||
    !(glm::dot(n, l) > 0.0))
  {
    return false;
  }
  tfar = light.Positional ? r * (1.0 - 1e-7) : r;
  return true;
}

/// A ray extent as Embree takes it (float; +infinity beyond float's range).
inline float RayExtent(double tfar)
{
  return tfar < 3.0e38 ? static_cast<float>(tfar) : std::numeric_limits<float>::infinity();
}

struct RayService::Internals
{
  RTCDevice Device = nullptr;
  RTCScene Scene = nullptr;
  ReferenceScene Data;
  ErrorHandler OnError;
  glm::dvec3 Center{ 0.0 };
  double Diagonal = 1.0;
  // Concatenated triangles: mesh index and triangle index within the mesh.
  std::vector<int32_t> TriMesh;
  std::vector<int32_t> TriLocal;
  std::vector<int32_t> TriFirst; // first concatenated triangle of each mesh
  std::vector<float> Opacity;    // of each mesh (geometry id), clamped to [0, 1]
  bool Transmission = false;     // some mesh has Opacity < 1
  bool FilterSupported = true;   // this Embree calls filter functions
  // Shadow culling: the hierarchy (of this scene, when Culler.GetNumberOfTriangles() matches),
  // the lights it classified (CullingKey), and per (triangle, light) the cells no ray of which
  // can be blocked (Unblocked, triangle-major; ShadowCulling::Classify's masks), per triangle
  // those cells for every shadowing light (ShadowFree).
  ShadowCulling Culler;
  bool CullerBuilt = false;
  std::vector<double> CullingKey;
  std::vector<uint32_t> Unblocked;
  std::vector<uint32_t> ShadowFree;
  // Per (triangle, light), like Unblocked: the cells all of whose rays an opaque closed mesh
  // blocks (ShadowCulling::ClassifyBlocked), none of them in Unblocked's.
  std::vector<uint32_t> Umbra;
  int Cullings = 0;
  // PrepareFacing's table: each triangle's face normal and centroid (FacesAway's arithmetic,
  // FacingOf).
  struct Facing
  {
    glm::dvec3 N, P;
  };
  std::vector<Facing> Facings;
  Facing FacingOf(int32_t global) const;
  // A Fragment hit's position, shading normal (towards the eye) and face normal, as
  // FragmentShadePoint computes them.
  void FragmentPoint(const PrimaryHit& hit, const glm::dvec3& eye, glm::dvec3& p, glm::dvec3& n,
    glm::dvec3& fn) const;

  void Report(const std::string& message) const
  {
    if (this->OnError)
    {
      this->OnError(message);
    }
  }
  void ReleaseScene()
  {
    if (this->Scene)
    {
      rtcReleaseScene(this->Scene);
      this->Scene = nullptr;
      --TestHooks::LiveEmbreeScenes();
    }
  }
  ~Internals()
  {
    this->ReleaseScene();
    if (this->Device)
    {
      rtcReleaseDevice(this->Device);
      --TestHooks::LiveEmbreeDevices();
    }
  }
  bool EnsureDevice();
  void Recentre(const ReferenceScene& scene);
  void AddMesh(const ReferenceMesh& m, int32_t meshIndex);
  std::vector<double> ShadowCullingKey() const;
  // Per mesh, ShadowCulling::InnerBall's ball (R = 0: none), in the culler's coordinates; found
  // once per scene (MeshBallsBuilt).
  std::vector<ShadowCulling::Ball> MeshBalls;
  bool MeshBallsBuilt = false;
  void BuildMeshBalls();
  std::vector<ShadowCulling::Ball> InnerBalls();
  // A point as Embree holds it: re-centred, in float; NaN out of Embree's range (kEmbreeLargest:
  // Embree skips the triangles that use it, as it skips the non-finite ones).
  glm::vec3 EmbreeVertex(const glm::dvec3& p) const
  {
    const glm::dvec3 q = p - this->Center;
    return IsInEmbreeRange(q) ? glm::vec3(q) : glm::vec3(std::numeric_limits<float>::quiet_NaN());
  }
  // The classification (other lights: classified again), and with the hierarchy (a new scene).
  void ForgetClassification()
  {
    std::vector<double>().swap(this->CullingKey);
    std::vector<uint32_t>().swap(this->Unblocked);
    std::vector<uint32_t>().swap(this->ShadowFree);
    std::vector<uint32_t>().swap(this->Umbra);
  }
  void ForgetShadowCulling()
  {
    this->CullerBuilt = false;
    this->ForgetClassification();
  }
  double AODistance() const
  {
    return this->Data.AODistance > 0.0 ? this->Data.AODistance : 0.1 * this->Diagonal;
  }
};

} // namespace vtkShadingCore

#endif
