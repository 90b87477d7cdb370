// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkBlinnPhongCore.h
 * @brief  VTK-free Blinn-Phong reflectance (GLM): the one model every renderer of vtkShading uses.
 *
 *   L = ka Ia + sum_lights [ kd (I/r^2) max(0, n.l) + ks (I/r^2) max(0, n.h)^p ],  h =
 * normalize(l+v)
 *
 * per colour channel, where ka, kd, ks already include the material colours (vtkProperty's
 * Ambient x AmbientColor, Diffuse x DiffuseColor, Specular x SpecularColor), Ia is the scene's
 * ambient (vtkRenderer::GetAmbient) and I a light's intensity times its colour. The GLSL in
 * vtkBlinnPhongPass is this file's twin; the CPU reference renderer calls it directly.
 *
 * Defined values for the hard cases (each one is a unit test):
 * - one deliberate addition to the formula: where n.l <= 0 a light adds neither diffuse nor
 *   specular (a light behind the surface lights no highlight);
 * - l = -v (l + v has no direction): the specular term is 0;
 * - p = 0: max(0, n.h)^0 = 1 wherever n.l > 0; n.h <= 0 with p > 0 (fractional or not) gives 0;
 *   large p (1e4) underflows cleanly to 0;
 * - r -> 0 (a light on the surface): r^2 is clamped below at MinDistance^2 (1e-6 scene units by
 *   default), so I/r^2 stays finite; a light exactly at the point (r = 0) has no direction and adds
 *   nothing;
 * - a zero-length interpolated normal: the caller's fallback (the face normal) is used;
 * - every result is finite; Clamp01() gives the displayed value;
 * - shadows and ambient occlusion, when a ray tracer provides them (Visibility), multiply each
 *   light's diffuse and specular terms by its visibility and the ambient term by the unoccluded
 *   fraction.
 */
#ifndef vtkBlinnPhongCore_h
#define vtkBlinnPhongCore_h

#include "vtkShadingEnums.h"

#include <glm/glm.hpp>

#include <cmath>
#include <vector>

namespace vtkShadingCore
{

struct BlinnPhongLight
{
  bool Positional = false;
  glm::dvec3 Position{ 0.0, 0.0, 1.0 };  ///< positional lights (same frame as the shaded point)
  glm::dvec3 ToLight{ 0.0, 0.0, 1.0 };   ///< directional lights: unit vector towards the light
  glm::dvec3 DiffuseI{ 1.0, 1.0, 1.0 };  ///< intensity x diffuse colour
  glm::dvec3 SpecularI{ 1.0, 1.0, 1.0 }; ///< intensity x specular colour
  Falloff Mode = Falloff::InverseSquare;
  glm::dvec3 Attenuation{ 1.0, 0.0, 0.0 }; ///< VTK's (constant, linear, quadratic)
  // Spot lights (positional, ConeAngle < 90 degrees), as VTK: cos of the cone half-angle, the
  // exponent and the unit direction the spot points along.
  bool Spot = false;
  double CosCone = -1.0;
  double SpotExponent = 1.0;
  glm::dvec3 SpotDirection{ 0.0, 0.0, -1.0 };
  /// How much of the light a shadow blocks (vtkLight::ShadowAttenuation): the light's terms are
  /// multiplied by 1 - ShadowAttenuation (1 - visibility). 0: the light casts no shadow.
  double ShadowAttenuation = 1.0;
};

struct BlinnPhongMaterial
{
  glm::dvec3 Ambient{ 0.0 };  ///< ka x ambient colour
  glm::dvec3 Diffuse{ 1.0 };  ///< kd x diffuse colour
  glm::dvec3 Specular{ 0.0 }; ///< ks x specular colour
  double Power = 1.0;         ///< p
};

/// Which terms a renderer evaluates (an unneeded term is not computed at all).
struct BlinnPhongTerms
{
  bool Ambient = true;
  bool Diffuse = true;
  bool Specular = true;
};

constexpr double kDefaultMinDistance = 1e-6;

/// max(0, x)^p with the defined values above (x = n.h, p >= 0).
inline double SpecularPower(double x, double p)
{
  if (p == 0.0)
  {
    return 1.0;
  }
  if (!(x > 0.0))
  {
    return 0.0;
  }
  return std::pow(x, p);
}

/// The factor I-independent part of one light: attenuation and spot, and the unit l (and, when
/// asked, the distance r to a positional light; infinity for a directional one).
/// Returns false when the light adds nothing at this point (r = 0, outside the spot cone).
inline bool LightGeometry(const BlinnPhongLight& light, const glm::dvec3& p, double minDistance,
  glm::dvec3& l, double& atten, double* distance = nullptr)
{
  if (!light.Positional)
  {
    l = light.ToLight;
    atten = 1.0;
    if (distance)
    {
      *distance = HUGE_VAL;
    }
    return true;
  }
  const glm::dvec3 d = light.Position - p;
  const double r2 = glm::dot(d, d);
  if (!(r2 > 0.0))
  {
    return false;
  }
  const double r = std::sqrt(r2);
  if (distance)
  {
    *distance = r;
  }
  l = d / r;
  if (light.Mode == Falloff::InverseSquare)
  {
    atten = 1.0 / std::max(r2, minDistance * minDistance);
  }
  else
  {
    const double den = light.Attenuation.x + light.Attenuation.y * r + light.Attenuation.z * r2;
    atten = den > 0.0 ? 1.0 / den : 0.0;
  }
  if (light.Spot)
  {
    const double c = glm::dot(-l, light.SpotDirection);
    if (c < light.CosCone)
    {
      return false;
    }
    atten *= SpecularPower(c, light.SpotExponent);
  }
  return true;
}

/**
 * Radiance leaving point p with unit normal n towards the eye at `eye` (all in one frame), not
 * clamped. `ia` is the scene ambient. Returns finite values for every finite input.
 */
/// Per-point light visibility (shadows) and ambient occlusion, from a ray tracer.
struct Visibility
{
  const double* Lights = nullptr; ///< one factor in [0, 1] per light; nullptr: all visible
  double Ambient = 1.0;           ///< unoccluded fraction of the hemisphere
};

inline glm::dvec3 BlinnPhong(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& eye,
  const BlinnPhongMaterial& m, const std::vector<BlinnPhongLight>& lights, const glm::dvec3& ia,
  const BlinnPhongTerms& terms = BlinnPhongTerms(), double minDistance = kDefaultMinDistance,
  const Visibility& vis = Visibility())
{
  glm::dvec3 out(0.0);
  if (terms.Ambient)
  {
    out += m.Ambient * ia * vis.Ambient;
  }
  if (!terms.Diffuse && !terms.Specular)
  {
    return out;
  }
  const glm::dvec3 toEye = eye - p;
  const double ve = glm::dot(toEye, toEye);
  const glm::dvec3 v = ve > 0.0 ? toEye / std::sqrt(ve) : n;
  for (size_t li = 0; li < lights.size(); ++li)
  {
    const BlinnPhongLight& light = lights[li];
    glm::dvec3 l;
    double atten;
    if (!LightGeometry(light, p, minDistance, l, atten))
    {
      continue;
    }
    if (vis.Lights)
    {
      atten *= vis.Lights[li];
    }
    const double nl = glm::dot(n, l);
    if (!(nl > 0.0))
    {
      continue; // behind the surface: no diffuse, no highlight
    }
    if (terms.Diffuse)
    {
      out += m.Diffuse * light.DiffuseI * (atten * nl);
    }
    if (terms.Specular)
    {
      const glm::dvec3 hv = l + v;
      const double hh = glm::dot(hv, hv);
      if (hh > 1e-24)
      {
        const double nh = glm::dot(n, hv) / std::sqrt(hh);
        out += m.Specular * light.SpecularI * (atten * SpecularPower(nh, m.Power));
      }
    }
  }
  return out;
}

/// The displayed value: each channel clamped to [0, 1] (NaN cannot occur, but maps to 0).
inline glm::dvec3 Clamp01(const glm::dvec3& c)
{
  glm::dvec3 r;
  for (int k = 0; k < 3; ++k)
  {
    r[k] = c[k] > 0.0 ? (c[k] < 1.0 ? c[k] : 1.0) : 0.0;
  }
  return r;
}

/// A unit normal from an interpolated one, or `fallback` when it has (almost) no length.
inline glm::dvec3 SafeNormalize(const glm::dvec3& n, const glm::dvec3& fallback)
{
  const double l2 = glm::dot(n, n);
  return l2 > 1e-20 && std::isfinite(l2) ? n / std::sqrt(l2) : fallback;
}

} // namespace vtkShadingCore

#endif
