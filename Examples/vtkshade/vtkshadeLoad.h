// SPDX-License-Identifier: BSD-3-Clause
// vtkshade's input: a mesh file read by the reader its extension names (.ply .obj .stl .off .vtp
// .vtu .vtk .gltf .glb: VTK's, and vtkshadeOFF for .off), in a child process, and triangulated.
#ifndef vtkshadeLoad_h
#define vtkshadeLoad_h

#include "vtkSmartPointer.h"

#include <string>

class vtkDataObject;
class vtkPolyData;

namespace vtkshade
{
class CapturingOutputWindow;

/// Reads path as triangles (the surfaces of volumetric data sets, composite data combined;
/// vertices and lines dropped). The reader runs in a forked child process, so that a reader that
/// aborts or crashes on a corrupt file becomes one error line. Throws Fail() for a missing,
/// unreadable, unsupported or empty file, and for one without polygons.
vtkSmartPointer<vtkPolyData> LoadSurface(const std::string& path, CapturingOutputWindow* log);

///@{
/// The steps of LoadSurface, for its fuzz harness (Testing/Fuzz/Readers):
/// - SurfaceOf: what a reader returned, validated (vtkshadeValidate.h), as poly data (the surface
///   of a volumetric data set, composite data combined), validated again; `what` starts the
///   error line ("cannot read 'file'");
/// - ToPayload / FromPayload: the poly data as the child sends it to the parent (binary legacy
///   format) and back, validated;
/// - Triangulated: the triangles LoadSurface returns (Fail() when there are none).
vtkSmartPointer<vtkPolyData> SurfaceOf(
  vtkDataObject* data, const std::string& what, CapturingOutputWindow* log);
std::string ToPayload(vtkPolyData* poly);
vtkSmartPointer<vtkPolyData> FromPayload(
  const std::string& payload, const std::string& what, CapturingOutputWindow* log);
vtkSmartPointer<vtkPolyData> Triangulated(
  vtkPolyData* input, const std::string& path, CapturingOutputWindow* log);
///@}

} // namespace vtkshade

#endif
