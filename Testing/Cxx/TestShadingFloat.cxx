// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of vtkShadingFloat.h: named constants, NextFloatUp/Down, the interpolation error
// bound and OffsetRayOrigin.
#include "vtkShadingFloat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace vtkShadingCore;

namespace
{
const float kInf = std::numeric_limits<float>::infinity();
const float kValues[] = { 0.0f, -0.0f, 1.0f, -1.0f, 0.1f, -3.5e-20f, 1.0e30f, -2.0e-38f,
  std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
  std::numeric_limits<float>::min(), std::numeric_limits<float>::max(),
  -std::numeric_limits<float>::max(), 123456.789f };
}

TEST(ShadingFloat, Constants)
{
  EXPECT_DOUBLE_EQ(Pi, std::acos(-1.0));
  EXPECT_DOUBLE_EQ(InvPi * Pi, 1.0);
  EXPECT_DOUBLE_EQ(Radians(180.0), Pi);
  EXPECT_DOUBLE_EQ(Radians(-90.0), -0.5 * Pi);
}

TEST(ShadingFloat, NextFloatUpAndDownAreNextafter)
{
  for (float f : kValues)
  {
    EXPECT_EQ(NextFloatUp(f), std::nextafter(f, kInf)) << f;
    EXPECT_EQ(NextFloatDown(f), std::nextafter(f, -kInf)) << f;
    EXPECT_GT(NextFloatUp(f), f) << f;
    EXPECT_LT(NextFloatDown(f), f) << f;
    if (f != 0.0f && std::fabs(f) > std::numeric_limits<float>::denorm_min())
    {
      EXPECT_EQ(NextFloatDown(NextFloatUp(f)), f) << f;
      EXPECT_EQ(NextFloatUp(NextFloatDown(f)), f) << f;
    }
  }
}

TEST(ShadingFloat, NextFloatEdges)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(std::isnan(NextFloatUp(nan)));
  EXPECT_TRUE(std::isnan(NextFloatDown(nan)));
  EXPECT_EQ(NextFloatUp(kInf), kInf);
  EXPECT_EQ(NextFloatDown(-kInf), -kInf);
  EXPECT_EQ(NextFloatUp(-kInf), -std::numeric_limits<float>::max());
  EXPECT_EQ(NextFloatDown(kInf), std::numeric_limits<float>::max());
  EXPECT_EQ(NextFloatUp(std::numeric_limits<float>::max()), kInf);
}

TEST(ShadingFloat, ErrorBoundCoversFloatInterpolation)
{
  // A ray tracer in float computes b0 q0 + b1 q1 + b2 q2 with float vertices and weights; the
  // bound must cover its distance to the exact point, far from the origin too.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (double scale : { 1.0, 1e3, 1e5, 1e6 })
  {
    int covered = 0, total = 0;
    for (int trial = 0; trial < 2000; ++trial)
    {
      glm::dvec3 q[3];
      for (auto& v : q)
      {
        for (int k = 0; k < 3; ++k)
        {
          v[k] = static_cast<float>(scale * (1.0 + unit(rng)) + unit(rng));
        }
      }
      double b[3] = { unit(rng), unit(rng), 0.0 };
      if (b[0] + b[1] > 1.0)
      {
        b[0] = 1.0 - b[0];
        b[1] = 1.0 - b[1];
      }
      b[1] = static_cast<float>(b[1]);
      b[0] = static_cast<float>(b[0]);
      b[2] = 1.0 - b[0] - b[1];
      const glm::dvec3 err = InterpolationErrorBound(q, b);
      for (int k = 0; k < 3; ++k)
      {
        const float fb0 = static_cast<float>(b[0]), fb1 = static_cast<float>(b[1]),
                    fb2 = static_cast<float>(b[2]);
        const float f = fb0 * static_cast<float>(q[0][k]) + fb1 * static_cast<float>(q[1][k]) +
          fb2 * static_cast<float>(q[2][k]);
        const double exact = b[0] * q[0][k] + b[1] * q[1][k] + b[2] * q[2][k];
        covered += std::fabs(f - exact) <= err[k] ? 1 : 0;
        ++total;
      }
    }
    EXPECT_EQ(covered, total) << "scale " << scale;
  }
}

TEST(ShadingFloat, OffsetRayOriginLeavesTheErrorBoxOnTheSideOfTheRay)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 5000; ++trial)
  {
    const double scale = std::pow(10.0, trial % 7);
    const glm::dvec3 p(scale * unit(rng), scale * unit(rng), scale * unit(rng));
    const glm::dvec3 err = glm::abs(p) * 1e-6 + glm::dvec3(1e-9);
    const glm::dvec3 ng = glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)));
    const glm::dvec3 w = glm::normalize(glm::dvec3(unit(rng), unit(rng), unit(rng)));
    const glm::dvec3 o = OffsetRayOrigin(p, err, ng, w);
    // The origin is a float, on w's side of the plane through p, past the projected error box.
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(o[k], static_cast<double>(static_cast<float>(o[k])));
    }
    const double reach =
      std::fabs(ng.x) * err.x + std::fabs(ng.y) * err.y + std::fabs(ng.z) * err.z;
    const double side = glm::dot(o - p, ng) * (glm::dot(w, ng) < 0.0 ? -1.0 : 1.0);
    EXPECT_GE(side, reach * (1.0 - 1e-9)) << trial;
  }
  // No error: the float rounding of p (nothing moves).
  const glm::dvec3 p(0.1, -2.5, 3.0);
  const glm::dvec3 o =
    OffsetRayOrigin(p, glm::dvec3(0.0), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1));
  EXPECT_EQ(o.x, static_cast<double>(0.1f));
  EXPECT_EQ(o.y, -2.5);
  EXPECT_EQ(o.z, 3.0);
}

TEST(ShadingFloat, FiniteAsFloat)
{
  EXPECT_TRUE(IsFiniteAsFloat(glm::dvec3(1e38, -1e38, 0.0)));
  EXPECT_FALSE(IsFiniteAsFloat(glm::dvec3(1e39, 0.0, 0.0))); // overflows float
  EXPECT_FALSE(IsFiniteAsFloat(glm::dvec3(0.0, std::nan(""), 0.0)));
  EXPECT_FALSE(IsFiniteAsFloat(glm::dvec3(0.0, 0.0, -std::numeric_limits<double>::infinity())));
}
