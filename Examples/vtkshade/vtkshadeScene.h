// SPDX-License-Identifier: BSD-3-Clause
// vtkshade's scene: the mesh's vertex normals, then one actor with a neutral material (and, with
// --ground, a grey ground plane under it), the renderer, the auto-fitted camera and the lights
// (--light, or a default rig scaled to the mesh).
#ifndef vtkshadeScene_h
#define vtkshadeScene_h

#include "vtkshadeArguments.h"

#include "vtkSmartPointer.h"

#include <vector>

class vtkPolyData;
class vtkRenderer;

namespace vtkshade
{
class CapturingOutputWindow;

/// vtkVertexNormals on surface with the options' weighting, printing its progress in steps of 10%
/// with --progress or for meshes of 500,000 triangles and more (never with --quiet).
vtkSmartPointer<vtkPolyData> ComputeNormals(
  vtkPolyData* surface, const Options& o, CapturingOutputWindow* log);

/// What is rendered: the renderer (with the actors, the camera and the lights) and the lights it
/// holds (for the summary line).
struct Scene
{
  vtkSmartPointer<vtkPolyData> Mesh;
  /// --ground: a square of triangles with up normals perpendicular to +y (the view-up before
  /// --camera), 1% of the mesh box's diagonal below the box, 3x its larger horizontal extent
  /// wide; a second actor with the mesh's material in a darker grey. Null without --ground.
  vtkSmartPointer<vtkPolyData> Ground;
  vtkSmartPointer<vtkRenderer> Renderer;
  std::vector<Light> Lights;
};

/// The scene of mesh (with normals) under the options. Fails for a mesh without extent.
Scene BuildScene(vtkPolyData* mesh, const Options& o);

} // namespace vtkshade

#endif
