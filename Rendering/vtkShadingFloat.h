// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingFloat.h
 * @brief  VTK-free floating-point helpers of the ray service: named constants, the float next to
 *         a float, the error bound of an interpolated point and a ray origin that cannot re-hit
 *         the surface it leaves (pbrt's habits, see Pharr, Jakob, Humphreys, "Physically Based
 *         Rendering", 3rd ed., section 3.9, "Managing rounding error").
 *
 * Each function has its unit test (Testing/Cxx/TestShadingFloat.cxx).
 */
#ifndef vtkShadingFloat_h
#define vtkShadingFloat_h

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace vtkShadingCore
{

constexpr double Pi = 3.14159265358979323846;
constexpr double InvPi = 0.31830988618379067154;

/// Degrees to radians.
constexpr double Radians(double degrees)
{
  return degrees * (Pi / 180.0);
}

/// The float next to f towards +infinity (std::nextafter without the library call); NaN and
/// +infinity are returned as they are, -0 and +0 both step to the smallest denormal.
inline float NextFloatUp(float f)
{
  if (std::isnan(f) || f == std::numeric_limits<float>::infinity())
  {
    return f;
  }
  if (f == 0.0f)
  {
    return std::numeric_limits<float>::denorm_min();
  }
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits = f > 0.0f ? bits + 1 : bits - 1;
  std::memcpy(&f, &bits, sizeof bits);
  return f;
}

/// The float next to f towards -infinity; NaN and -infinity are returned as they are.
inline float NextFloatDown(float f)
{
  if (std::isnan(f) || f == -std::numeric_limits<float>::infinity())
  {
    return f;
  }
  if (f == 0.0f)
  {
    return -std::numeric_limits<float>::denorm_min();
  }
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits = f > 0.0f ? bits - 1 : bits + 1;
  std::memcpy(&f, &bits, sizeof bits);
  return f;
}

/**
 * A bound (per component) on the error of the point sum_k b[k] q[k] (k < n) computed from float
 * vertices q[k] (converted exactly to double) with weights b[k] that sum to 1, as a ray tracer in
 * float computes it: (n + 1) float epsilons of the magnitudes involved, plus two of the result.
 */
inline glm::dvec3 InterpolationErrorBound(const glm::dvec3* q, const double* b, int n)
{
  const double eps = std::numeric_limits<float>::epsilon();
  glm::dvec3 sum(0.0), mag(0.0);
  for (int k = 0; k < n; ++k)
  {
    sum += b[k] * q[k];
    mag += std::fabs(b[k]) * glm::abs(q[k]);
  }
  return (n + 1.0) * eps * mag + 2.0 * eps * glm::abs(sum);
}

/// The bound of a triangle's point (three corners).
inline glm::dvec3 InterpolationErrorBound(const glm::dvec3 q[3], const double b[3])
{
  return InterpolationErrorBound(q, b, 3);
}

/**
 * The origin of a ray leaving point p (in double, with per-component error bound `error`) of a
 * surface with geometric normal ng towards direction w: p moved along ng (to w's side) by the
 * projection of the error box on ng, then rounded to float away from the surface, so the ray
 * cannot re-hit the surface it starts on. A zero error leaves p as its float rounding.
 */
inline glm::dvec3 OffsetRayOrigin(
  const glm::dvec3& p, const glm::dvec3& error, const glm::dvec3& ng, const glm::dvec3& w)
{
  const double d =
    std::fabs(ng.x) * error.x + std::fabs(ng.y) * error.y + std::fabs(ng.z) * error.z;
  glm::dvec3 offset = d * ng;
  if (glm::dot(w, ng) < 0.0)
  {
    offset = -offset;
  }
  const glm::dvec3 po = p + offset;
  glm::dvec3 out;
  for (int k = 0; k < 3; ++k)
  {
    float f = static_cast<float>(po[k]);
    if (offset[k] > 0.0)
    {
      f = NextFloatUp(f);
    }
    else if (offset[k] < 0.0)
    {
      f = NextFloatDown(f);
    }
    out[k] = f;
  }
  return out;
}

/// True when every component of v is finite once rounded to float (what Embree receives).
inline bool IsFiniteAsFloat(const glm::dvec3& v)
{
  return std::isfinite(static_cast<float>(v.x)) && std::isfinite(static_cast<float>(v.y)) &&
    std::isfinite(static_cast<float>(v.z));
}

/**
 * Embree's range: the largest magnitude a ray's origin and direction components and a vertex
 * coordinate may have. Embree's own bound is FLT_LARGE (1.844e18f): its ray.valid() assertion
 * (which Debian's build keeps) aborts on a ray beyond it, and its builders drop vertices beyond
 * it. The service keeps a margin below it, so values computed near the bound stay inside.
 */
constexpr double kEmbreeLargest = 1.0e18;

/// True when v, rounded to float, is finite and within Embree's range (every component).
inline bool IsInEmbreeRange(const glm::dvec3& v)
{
  for (int k = 0; k < 3; ++k)
  {
    const float f = static_cast<float>(v[k]);
    if (!(std::fabs(f) <= static_cast<float>(kEmbreeLargest)))
    {
      return false; // NaN, infinite or too large
    }
  }
  return true;
}

/// True when t is a ray extent Embree accepts: not NaN and >= 0 (+infinity is allowed).
inline bool IsValidRayExtent(float t)
{
  return t >= 0.0f;
}

} // namespace vtkShadingCore

#endif
