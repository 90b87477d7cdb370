// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingSampling.h
 * @brief  VTK-free deterministic sampling of the ray service: the base-2 radical inverse (van der
 *         Corput), a 64-bit hash to [0, 1), and cosine-weighted hemisphere directions from a
 *         rotated Hammersley set (Pharr, Jakob, Humphreys, "Physically Based Rendering", 3rd ed.,
 *         sections 7.4 and 13.6.3), so images with ambient occlusion are reproducible.
 *
 * Each function has its unit test (Testing/Cxx/TestShadingSampling.cxx).
 */
#ifndef vtkShadingSampling_h
#define vtkShadingSampling_h

#include "vtkShadingFloat.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace vtkShadingCore
{

/// Van der Corput radical inverse in base 2: the bits of i mirrored behind the binary point.
inline double RadicalInverse2(uint32_t i)
{
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
  i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
  i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
  i = ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
  return static_cast<double>(i) * (1.0 / 4294967296.0);
}

/// A 64-bit finaliser (MurmurHash3's fmix64) mapped to a double in [0, 1).
inline double HashUnit(uint64_t x)
{
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ull;
  x ^= x >> 33;
  return static_cast<double>(x >> 11) * (1.0 / 9007199254740992.0);
}

/**
 * A point key from a position (the bits of its three doubles) and a tag (e.g. the side of a
 * vertex): the same point gets the same AO rotation whatever its index, so the pieces of a
 * distributed mesh (other numbering, other order) trace the serial mesh's rays.
 */
inline uint64_t PositionKey(const glm::dvec3& p, uint64_t tag)
{
  uint64_t key = tag * 0x9e3779b97f4a7c15ull;
  for (int k = 0; k < 3; ++k)
  {
    const double v = p[k] == 0.0 ? 0.0 : p[k]; // -0 and +0 alike
    uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof(bits));
    key ^= bits + 0x9e3779b97f4a7c15ull + (key << 6) + (key >> 2);
  }
  return key;
}

/**
 * Cosine-weighted directions around a unit normal: sample s of `count` is the Hammersley point
 * ((s + 0.5) / count, RadicalInverse2(s)), shifted modulo 1 by a per-point rotation (r1, r2)
 * (Cranley-Patterson), mapped to the disk (r = sqrt(u), phi = 2 pi v) and lifted to the
 * hemisphere (Malley's method), so the directions have density cos(theta) / pi.
 */
class CosineHemisphere
{
public:
  /// The frame around unit normal n, rotated by the hash of `pointKey`.
  CosineHemisphere(const glm::dvec3& n, uint64_t pointKey, int count)
    : N(n)
    , Count(count)
    , R1(HashUnit(pointKey * 2 + 1))
    , R2(HashUnit(pointKey * 2 + 2))
  {
    const glm::dvec3 t0 = std::fabs(n.x) > 0.5 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    this->U = glm::normalize(glm::cross(t0, n));
    this->V = glm::cross(n, this->U);
  }

  /// Direction s (0 <= s < count).
  glm::dvec3 operator()(int s) const
  {
    double u = (s + 0.5) / this->Count + this->R1;
    double v = RadicalInverse2(static_cast<uint32_t>(s)) + this->R2;
    u -= std::floor(u);
    v -= std::floor(v);
    const double r = std::sqrt(u), phi = 2.0 * Pi * v;
    return r * std::cos(phi) * this->U + r * std::sin(phi) * this->V +
      std::sqrt(std::max(0.0, 1.0 - u)) * this->N;
  }

private:
  glm::dvec3 N, U, V;
  int Count;
  double R1, R2;
};

} // namespace vtkShadingCore

#endif
