// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingSceneExtras.h
 * @brief  What the scene reader and the visibility stage add to the ray-traced scene beyond one
 *         vtkPolyData per actor: the poly-data blocks of composite data sets, and occluders
 *         given as world-coordinate surfaces (the surfaces other MPI ranks draw).
 *
 * Private to the module (not installed).
 */
#ifndef vtkShadingSceneExtras_h
#define vtkShadingSceneExtras_h

#include "vtkShadingRayService.h"
#include "vtkShadingSceneReader.h"

#include <vector>

class vtkActor;
class vtkMapper;
class vtkPolyData;

namespace vtkShadingScene
{
/**
 * Appends to `meshes` one SceneMesh per visible poly-data leaf with points of the composite data
 * set that `mapper` (a vtkCompositePolyDataMapper2) draws for `actor`, in the composite's
 * traversal order; block visibility from the mapper's vtkCompositeDataDisplayAttributes. Returns
 * the number appended (0 when the mapper's input is not composite).
 */
int AppendCompositeBlocks(vtkActor* actor, vtkMapper* mapper, std::vector<SceneMesh>& meshes);

/**
 * Appends `occluders` (points in world coordinates, polygons and strips) to `meshes` as one
 * triangle mesh that only occludes (no material, face normals); nothing when it has no triangles.
 * Returns whether a mesh was appended.
 */
bool AppendOccluders(vtkPolyData* occluders, std::vector<vtkShadingCore::ReferenceMesh>& meshes);
} // namespace vtkShadingScene

#endif
