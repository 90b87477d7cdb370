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

/// The values, as plain constants: VTK's wrapping tools read the VTK classes' enums (FACE, ...,
/// INVERSE_SQUARE, ...) that are defined from them, which they cannot do through a cast.
enum ShadingValues : int
{
  FaceValue = 0,
  VertexValue = 1,
  FragmentValue = 2,
  InverseSquareValue = 0,
  VTKAttenuationValue = 1
};

/// Where the model is evaluated: once per triangle, per vertex (colours interpolated), or per
/// fragment (normals interpolated).
enum class ShadingFrequency : int
{
  Face = FaceValue,
  Vertex = VertexValue,
  Fragment = FragmentValue
};

/// How a positional light falls off with distance r.
enum class Falloff : int
{
  InverseSquare = InverseSquareValue, ///< the seed's physical 1/r^2
  VTKAttenuation =
    VTKAttenuationValue ///< 1 / (c0 + c1 r + c2 r^2) with the light's attenuation values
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
