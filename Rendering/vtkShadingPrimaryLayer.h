// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingPrimaryLayer.h
 * @brief  VTK-free: which meshes a batch of primary rays may hit, in a scene with translucent
 *         meshes (an Embree intersection filter function on every mesh of such scenes).
 *
 * Layers: RayService::AllMeshes (-1), RayService::OpaqueMeshes (-2, opacity 1 only) or one mesh
 * index (that mesh only). vtkBlinnPhongPass's Fragment visibility traces its opaque pixel layer
 * through the opaque meshes and one layer per translucent mesh. Private to the core (only
 * vtkShadingRayService.cxx includes it).
 */
#ifndef vtkShadingPrimaryLayer_h
#define vtkShadingPrimaryLayer_h

#include <embree3/rtcore.h>

#include <cstdint>

namespace vtkShadingCore
{

class PrimaryLayer
{
public:
  /// The context of a query of `layer`, for meshes of opacities `opacity` (by geometry id).
  RTCIntersectContext* Begin(const float* opacity, int32_t layer);
  /// The intersection filter function of every mesh of a scene with translucent meshes.
  static void IntersectFilter(const RTCFilterFunctionNArguments* args);

private:
  struct Context
  {
    RTCIntersectContext Embree; // first: Embree hands the filter a pointer to it
    const float* Opacity;
    int32_t Layer;
  };
  Context Ctx{};
};

} // namespace vtkShadingCore

#endif
