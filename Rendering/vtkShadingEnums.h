// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingEnums.h
 * @brief  The shading frequencies and falloff laws of vtkShading, defined once (VTK-free, no
 *         dependencies): the core (vtkBlinnPhongCore.h, the ray service, the CPU reference) uses
 *         them as they are, and the VTK classes' FACE / VERTEX / FRAGMENT and INVERSE_SQUARE /
 *         VTK_ATTENUATION constants are these values.
 */
#ifndef vtkShadingEnums_h
#define vtkShadingEnums_h

namespace vtkShadingCore
{

/// Where the model is evaluated: once per triangle, per vertex (colours interpolated), or per
/// fragment (normals interpolated).
enum class ShadingFrequency : int
{
  Face = 0,
  Vertex = 1,
  Fragment = 2
};

/// How a positional light falls off with distance r.
enum class Falloff : int
{
  InverseSquare = 0, ///< the seed's physical 1/r^2
  VTKAttenuation = 1 ///< 1 / (c0 + c1 r + c2 r^2) with the light's attenuation values
};

/// "Face", "Vertex", "Fragment" (or "Unknown" for a value out of range).
inline const char* FrequencyName(int frequency)
{
  switch (frequency)
  {
    case static_cast<int>(ShadingFrequency::Face):
      return "Face";
    case static_cast<int>(ShadingFrequency::Vertex):
      return "Vertex";
    case static_cast<int>(ShadingFrequency::Fragment):
      return "Fragment";
    default:
      return "Unknown";
  }
}

} // namespace vtkShadingCore

#endif
