// SPDX-License-Identifier: BSD-3-Clause
// vtkshade --write-irradiance OUT.vtp: the mesh's light as data (vtkLightVisibility) under the
// scene's lights, written with vtkXMLPolyDataWriter.
#ifndef vtkshadeIrradiance_h
#define vtkshadeIrradiance_h

#include "vtkSmartPointer.h"

#include <vector>

class vtkLight;
class vtkRenderer;

namespace vtkshade
{
class CapturingOutputWindow;
struct Options;
struct Scene;

/// Copies of the renderer's lights in world coordinates, as scene lights without a transform:
/// a headlight at the camera looking at its focal point, a camera light through the camera's
/// light transform, a scene light through its own transform matrix (if any). The order is the
/// renderer's; switched-off lights are kept (vtkLightVisibility gives them a zero component).
std::vector<vtkSmartPointer<vtkLight>> WorldLights(vtkRenderer* renderer);

/// Runs vtkLightVisibility on the scene's mesh (with its point normals) under WorldLights() of
/// its renderer, with --ao N samples, and writes the output to o.Irradiance. Prints one
/// "irradiance:" line unless --quiet. Fails when the filter reports an error or the file cannot
/// be written.
void WriteIrradiance(const Scene& scene, const Options& o, CapturingOutputWindow* log);

} // namespace vtkshade

#endif
