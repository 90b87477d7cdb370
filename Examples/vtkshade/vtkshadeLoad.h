// SPDX-License-Identifier: BSD-3-Clause
// vtkshade's input: a mesh file read by the reader its extension names (.ply .obj .stl .off .vtp
// .vtu .vtk .gltf .glb: VTK's, and vtkshadeOFF for .off), in a child process, and triangulated.
#ifndef vtkshadeLoad_h
#define vtkshadeLoad_h

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace vtkshade
{
class CapturingOutputWindow;

/// Reads path as triangles (the surfaces of volumetric data sets, composite data combined;
/// vertices and lines dropped). The reader runs in a forked child process, so that a reader that
/// aborts or crashes on a corrupt file becomes one error line. Throws Fail() for a missing,
/// unreadable, unsupported or empty file, and for one without polygons.
vtkSmartPointer<vtkPolyData> LoadSurface(const std::string& path, CapturingOutputWindow* log);

} // namespace vtkshade

#endif
