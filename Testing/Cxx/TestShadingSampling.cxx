// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of vtkShadingSampling.h: the radical inverse, the hash and the cosine-weighted
// hemisphere directions.
#include "vtkShadingSampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace vtkShadingCore;

TEST(ShadingSampling, RadicalInverse2MirrorsTheBits)
{
  EXPECT_EQ(RadicalInverse2(0), 0.0);
  EXPECT_EQ(RadicalInverse2(1), 0.5);
  EXPECT_EQ(RadicalInverse2(2), 0.25);
  EXPECT_EQ(RadicalInverse2(3), 0.75);
  EXPECT_EQ(RadicalInverse2(6), 0.375);
  EXPECT_EQ(RadicalInverse2(0x80000000u), 1.0 / 4294967296.0);
  EXPECT_LT(RadicalInverse2(0xffffffffu), 1.0);
  // The first 2^k values are the k-bit fractions, each once.
  std::set<double> seen;
  for (uint32_t i = 0; i < 1024; ++i)
  {
    const double v = RadicalInverse2(i);
    EXPECT_EQ(v * 1024.0, std::floor(v * 1024.0));
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 1024u);
}

TEST(ShadingSampling, HashUnitIsDeterministicAndUniform)
{
  double sum = 0.0;
  int low = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i)
  {
    const double h = HashUnit(static_cast<uint64_t>(i));
    ASSERT_GE(h, 0.0);
    ASSERT_LT(h, 1.0);
    EXPECT_EQ(h, HashUnit(static_cast<uint64_t>(i)));
    sum += h;
    low += h < 0.25 ? 1 : 0;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(static_cast<double>(low) / n, 0.25, 0.005);
  EXPECT_NE(HashUnit(1), HashUnit(2));
}

TEST(ShadingSampling, CosineHemisphereHasCosineDensity)
{
  // For density cos(theta)/pi: E[cos theta] = 2/3 and E[cos^2 theta] = 1/2.
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
  double c1 = 0.0, c2 = 0.0;
  glm::dvec3 mean(0.0);
  const int points = 200, count = 64;
  for (int p = 0; p < points; ++p)
  {
    const CosineHemisphere h(n, static_cast<uint64_t>(p), count);
    for (int s = 0; s < count; ++s)
    {
      const glm::dvec3 w = h(s);
      ASSERT_NEAR(glm::length(w), 1.0, 1e-12);
      const double c = glm::dot(w, n);
      ASSERT_GE(c, 0.0);
      c1 += c;
      c2 += c * c;
      mean += w;
    }
  }
  const double total = static_cast<double>(points) * count;
  EXPECT_NEAR(c1 / total, 2.0 / 3.0, 0.005);
  EXPECT_NEAR(c2 / total, 0.5, 0.005);
  // Symmetric about the normal: the mean direction is along n.
  mean /= total;
  EXPECT_NEAR(glm::length(mean - glm::dot(mean, n) * n), 0.0, 0.01);
}

TEST(ShadingSampling, CosineHemisphereIsReproduciblePerPoint)
{
  const glm::dvec3 n(0.0, 0.0, 1.0);
  const CosineHemisphere a(n, 42, 8), b(n, 42, 8), c(n, 43, 8);
  int differ = 0;
  for (int s = 0; s < 8; ++s)
  {
    EXPECT_EQ(a(s), b(s));
    differ += a(s) != c(s) ? 1 : 0;
  }
  EXPECT_EQ(differ, 8); // another point is rotated differently
}
