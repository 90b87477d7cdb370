// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingSceneReader.h
 * @brief  The scene reader: a vtkRenderer's lights, lit meshes and materials as the shading model
 *         (vtkBlinnPhongCore.h) and the ray service (vtkShadingRayService.h) see them.
 *
 * The one place that reads a VTK scene for vtkShading: vtkBlinnPhongPass (its scene plan, its
 * light uniforms in view coordinates and its ray-traced meshes), vtkShadingReferenceRenderer
 * (which shades in world coordinates) and the study all call it, so the GPU and the CPU
 * reference see the same lights, the same triangles and the same materials. Private to the
 * module (not installed).
 */
#ifndef vtkShadingSceneReader_h
#define vtkShadingSceneReader_h

#include "vtkBlinnPhongCore.h"
#include "vtkShadingRayService.h"
#include "vtkShadingRenderingModule.h" // for export macro
#include "vtkType.h"

#include <algorithm> // for std::equal
#include <string>
#include <vector>

class vtkActor;
class vtkLight;
class vtkPolyData;
class vtkRenderer;

namespace vtkShadingScene
{

struct SceneLight
{
  /// The model light, in world coordinates (Position is set for every light).
  vtkShadingCore::BlinnPhongLight Light;
  /// The light's focal point in world coordinates.
  glm::dvec3 FocalPoint{ 0.0 };
  /// Headlights and camera lights follow the camera (scene lights do not).
  bool FollowsCamera = false;
};

/// A lit surface actor of Meshes(): where a ray-traced mesh comes from.
struct SceneMesh
{
  vtkActor* Actor = nullptr;
  vtkPolyData* Data = nullptr;
  vtkMTimeType DataTime = 0;      ///< the poly data's MTime
  double Matrix[16] = {};         ///< the actor's matrix
  vtkIdType PolygonTriangles = 0; ///< triangles from polygons (the strips' follow); set by
                                  ///< ReferenceMeshes()
  bool Block = false;             ///< a block of a composite data set (AppendCompositeBlocks)
  /// The same triangles in the same place: same actor, data (and its MTime) and matrix.
  bool SameGeometry(const SceneMesh& o) const
  {
    return this->Actor == o.Actor && this->Data == o.Data && this->DataTime == o.DataTime &&
      std::equal(this->Matrix, this->Matrix + 16, o.Matrix);
  }
};

/**
 * The switched-on lights of `renderer` with a positive intensity, in world coordinates:
 * headlights at the camera looking at its focal point, camera lights through the camera's
 * inverse view transform, scene lights through their transform matrix. I = Intensity x
 * DiffuseColor (diffuse) and x SpecularColor (specular); positional lights fall off by
 * `falloff`; positional lights with a cone angle below 90 degrees are spots, as in VTK.
 */
VTKSHADINGRENDERING_EXPORT std::vector<SceneLight> Lights(
  vtkRenderer* renderer, vtkShadingCore::Falloff falloff);

/**
 * One vtkLight as the model sees it, at world position `pos` looking at `focal`: I = Intensity x
 * DiffuseColor (diffuse) and x SpecularColor (specular), VTK's attenuation values, a spot when
 * positional with a cone angle below 90 degrees, its ShadowAttenuation clamped to [0, 1].
 */
VTKSHADINGRENDERING_EXPORT SceneLight LightAt(
  vtkLight* light, const glm::dvec3& pos, const glm::dvec3& focal, vtkShadingCore::Falloff falloff);

/**
 * Appends the triangles of `pd`'s polygons (fanned 0, k, k+1) and strips (split, alternate
 * triangles flipped) to `triangles`, in cell order; ids out of range are skipped. Returns the
 * number of triangles from polygons.
 */
VTKSHADINGRENDERING_EXPORT vtkIdType Triangulate(
  vtkPolyData* pd, std::vector<glm::u32vec3>& triangles);

/**
 * Why `pd`'s cells cannot be used (empty when they can): each cell array must be consistent
 * (offsets from 0, not decreasing, ending at the connectivity's size) and every id in
 * [0, number of points).
 */
VTKSHADINGRENDERING_EXPORT std::string CellsProblem(vtkPolyData* pd);

/// What the lit props of a renderer ask of the model (the scene plan's inputs).
struct SceneMaterials
{
  bool AnySurface = false;  ///< some visible actor has a lit property
  bool Ambient = false;     ///< the renderer's Ia is not 0 and some lit property has ka > 0
  bool Specular = false;    ///< some lit property has ks > 0 with a specular colour
  bool Translucent = false; ///< some lit property has an opacity below 1
};

/**
 * The materials of `renderer`'s visible actors (front and back properties) that are lit.
 */
VTKSHADINGRENDERING_EXPORT SceneMaterials Materials(vtkRenderer* renderer);

/**
 * The visible, lit, surface-represented actors of `renderer` whose mapper's input is a
 * vtkPolyData with points, in the order of the renderer's actor collection (their pipelines are
 * updated first, as a render would).
 */
VTKSHADINGRENDERING_EXPORT std::vector<SceneMesh> Meshes(vtkRenderer* renderer);

/**
 * Appends each of `sources` to `meshes` as triangles in world coordinates: points through the
 * actor matrix, active point normals through its normal matrix (none: zero normals, so the face
 * normal is used), polygons fanned (0, k, k+1), strips split, and the vtkProperty's material
 * (vtkShadingActorKeys::SPECULAR_POWER() included) and its opacity (as an occluder). Sets each
 * source's PolygonTriangles.
 */
VTKSHADINGRENDERING_EXPORT void ReferenceMeshes(
  std::vector<SceneMesh>& sources, std::vector<vtkShadingCore::ReferenceMesh>& meshes);

} // namespace vtkShadingScene

#endif
