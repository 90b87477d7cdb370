// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the VTK-free normals core (vtkShadingNormalsCore.h).
#include "vtkShadingNormalsCore.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

using namespace vtkShadingCore;

namespace
{
Vec3<double> Unit(const Vec3<double>& v)
{
  const double l = std::sqrt(Dot(v, v));
  return { v.x / l, v.y / l, v.z / l };
}
// Exact-enough normal of the triangle as stored, in long double.
Vec3<double> StoredNormal(const Vec3<double>& p0, const Vec3<double>& p1, const Vec3<double>& p2)
{
  const long double ax = (long double)p1.x - p0.x, ay = (long double)p1.y - p0.y,
                    az = (long double)p1.z - p0.z;
  const long double bx = (long double)p2.x - p0.x, by = (long double)p2.y - p0.y,
                    bz = (long double)p2.z - p0.z;
  const long double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
  const long double l = std::sqrt(cx * cx + cy * cy + cz * cz);
  return { static_cast<double>(cx / l), static_cast<double>(cy / l), static_cast<double>(cz / l) };
}
double AngleBetween(const Vec3<float>& a, const Vec3<double>& b)
{
  const Vec3<double> ad = Cast<double>(a);
  const Vec3<double> c = Cross(ad, b);
  return std::atan2(std::sqrt(Dot(c, c)), Dot(ad, b));
}
template <typename T>
void Corners(NormalWeighting w, const Vec3<T>& p0, const Vec3<T>& p1, const Vec3<T>& p2,
  Corner out[3], bool* ok)
{
  *ok = TriangleCorners(w, p0, p1, p2, 1.0f, out);
}
const NormalWeighting kAll[] = { NormalWeighting::Uniform, NormalWeighting::Area,
  NormalWeighting::Angle, NormalWeighting::Max };
}

TEST(NormalsCore, AtanPolynomialMatchesLibm)
{
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i)
  {
    const float y = static_cast<float>(i) / 200000.0f;
    for (float x : { 1.0f, -1.0f, 0.25f, -0.25f, 3.0f })
    {
      const double ref = std::atan2(static_cast<double>(y), static_cast<double>(x));
      worst = std::max(worst, std::fabs(Atan2NonNegative(y, x) - ref));
    }
  }
  EXPECT_LT(worst, 4e-7); // under 2 float ulps of pi
  // Relative accuracy down to tiny angles (needle corners), where the polynomial's argument is
  // floored against denormals.
  double worstRelative = 0.0;
  for (double t = 1.0; t > 1e-30; t *= 0.37)
  {
    const float ft = static_cast<float>(t);
    const double ref = std::atan(static_cast<double>(ft));
    worstRelative = std::max(worstRelative, std::fabs(AtanUnit(ft) - ref) / ref);
  }
  EXPECT_LT(worstRelative, 3e-7);
  EXPECT_EQ(Atan2NonNegative(0.0f, 0.0f), 0.0f);
  EXPECT_NEAR(Atan2NonNegative(1.0f, 0.0f), 1.5707963, 2e-7);
  EXPECT_NEAR(Atan2NonNegative(0.0f, -1.0f), 3.1415927, 3e-7);
}

TEST(NormalsCore, TriangleWeightsFollowTheirDefinitions)
{
  // Right triangle with legs 2 (x) and 1 (y) in the z = 0 plane.
  const Vec3<double> p0{ 0, 0, 0 }, p1{ 2, 0, 0 }, p2{ 0, 1, 0 };
  Corner c[3];
  bool ok;
  Corners(NormalWeighting::Uniform, p0, p1, p2, c, &ok);
  ASSERT_TRUE(ok);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_FLOAT_EQ(c[k].z, 1.0f);
    EXPECT_FLOAT_EQ(c[k].x, 0.0f);
  }
  Corners(NormalWeighting::Area, p0, p1, p2, c, &ok);
  ASSERT_TRUE(ok);
  EXPECT_FLOAT_EQ(c[0].z, 1.0f); // area = 2 * 1 / 2
  Corners(NormalWeighting::Angle, p0, p1, p2, c, &ok);
  ASSERT_TRUE(ok);
  EXPECT_NEAR(c[0].z, 3.14159265 / 2, 3e-7);
  EXPECT_NEAR(c[1].z, std::atan2(1.0, 2.0), 3e-7);
  EXPECT_NEAR(c[2].z, std::atan2(2.0, 1.0), 3e-7);
  EXPECT_NEAR(c[0].z + c[1].z + c[2].z, 3.14159265, 5e-7);
  Corners(NormalWeighting::Max, p0, p1, p2, c, &ok);
  ASSERT_TRUE(ok);
  // |a x b| / (|a|^2 |b|^2) = sin(angle) / (|a| |b|).
  const double l01 = 4, l02 = 1, l12 = 5, cz = 2;
  EXPECT_FLOAT_EQ(c[0].z, static_cast<float>(cz / (l01 * l02)));
  EXPECT_FLOAT_EQ(c[1].z, static_cast<float>(cz / (l01 * l12)));
  EXPECT_FLOAT_EQ(c[2].z, static_cast<float>(cz / (l02 * l12)));
}

TEST(NormalsCore, DegenerateTrianglesContributeNothing)
{
  Corner c[3];
  bool ok = true;
  for (NormalWeighting w : kAll)
  {
    // Collinear points, a repeated point, and all three equal.
    Corners(w, Vec3<double>{ 0, 0, 0 }, Vec3<double>{ 1, 1, 1 }, Vec3<double>{ 2, 2, 2 }, c, &ok);
    EXPECT_FALSE(ok) << NormalWeightingName(w);
    Corners(w, Vec3<float>{ 0, 0, 0 }, Vec3<float>{ 1, 0, 0 }, Vec3<float>{ 1, 0, 0 }, c, &ok);
    EXPECT_FALSE(ok) << NormalWeightingName(w);
    Corners(w, Vec3<float>{ 3, 3, 3 }, Vec3<float>{ 3, 3, 3 }, Vec3<float>{ 3, 3, 3 }, c, &ok);
    EXPECT_FALSE(ok) << NormalWeightingName(w);
  }
}

TEST(NormalsCore, SliversKeepAccurateNormals)
{
  // A needle (one angle 1e-9 rad) and a cap (one angle close to pi), tilted out of every plane.
  const Vec3<double> u{ 0.48, 0.6, 0.64 }; // unit
  const Vec3<double> v = Unit(Cross(u, Vec3<double>{ 0, 0, 1 }));
  const Vec3<double> n = Cross(u, v);
  const double eps[] = { 1e-3, 1e-6, 1e-9, 1e-12 };
  for (double e : eps)
  {
    const Vec3<double> p0{ 0.0, 0.0, 0.0 };
    const Vec3<double> needle1{ u.x, u.y, u.z };
    const Vec3<double> needle2{ u.x + e * v.x, u.y + e * v.y, u.z + e * v.z };
    const Vec3<double> cap{ 0.5 * u.x + e * v.x, 0.5 * u.y + e * v.y, 0.5 * u.z + e * v.z };
    for (NormalWeighting w : kAll)
    {
      Corner c[3];
      bool ok;
      Corners(w, p0, needle1, needle2, c, &ok);
      ASSERT_TRUE(ok) << e;
      // The stored triangle's own plane (it differs from n by rounding of the points).
      const Vec3<double> nn = StoredNormal(p0, needle1, needle2);
      EXPECT_LT(std::fabs(Dot(nn, n)), 1.0 + 1e-12);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_TRUE(std::isfinite(c[k].x) && std::isfinite(c[k].y) && std::isfinite(c[k].z));
        if (Dot(Cast<double>(c[k]), Cast<double>(c[k])) > 0)
        {
          EXPECT_LT(AngleBetween(c[k], nn), 1e-6) << NormalWeightingName(w) << " needle " << e;
        }
      }
      Corners(w, p0, needle1, cap, c, &ok);
      ASSERT_TRUE(ok) << e;
      const Vec3<double> nc = StoredNormal(p0, needle1, cap);
      for (int k = 0; k < 3; ++k)
      {
        if (Dot(Cast<double>(c[k]), Cast<double>(c[k])) > 0)
        {
          EXPECT_LT(AngleBetween(c[k], nc), 1e-6) << NormalWeightingName(w) << " cap " << e;
          EXPECT_LT(AngleBetween(c[k], n), 1e-6 + 1e-15 / e) << NormalWeightingName(w);
        }
      }
    }
  }
}

TEST(NormalsCore, ContributionsAreScaleInvariantInDirection)
{
  const Vec3<double> p0{ 0.1, 0.2, 0.3 }, p1{ 1.1, 0.25, 0.2 }, p2{ 0.3, 1.0, 0.6 };
  for (NormalWeighting w : kAll)
  {
    Corner ref[3];
    bool ok;
    Corners(w, p0, p1, p2, ref, &ok);
    ASSERT_TRUE(ok);
    for (double s : { 1e-8, 1e8 })
    {
      Corner c[3];
      Corners(w, Scale(p0, s), Scale(p1, s), Scale(p2, s), c, &ok);
      ASSERT_TRUE(ok);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_LT(AngleBetween(c[k], Unit(Cast<double>(ref[k]))), 1e-6);
      }
    }
  }
}

TEST(NormalsCore, PolygonMatchesItsTriangles)
{
  // A planar convex quad: Newell's normal equals the sum of its two triangles' area vectors.
  const std::vector<Vec3<double>> q = { { 0, 0, 0 }, { 2, 0, 0 }, { 2, 1, 0.5 }, { 0, 1, 0.5 } };
  auto rel = [&](int i) { return Sub(q[i], q[0]); };
  const Vec3<double> nw = NewellNormal(4, rel);
  const Vec3<double> t1 = Cross(Sub(q[1], q[0]), Sub(q[2], q[0]));
  const Vec3<double> t2 = Cross(Sub(q[2], q[0]), Sub(q[3], q[0]));
  EXPECT_NEAR(nw.x, t1.x + t2.x, 1e-12);
  EXPECT_NEAR(nw.y, t1.y + t2.y, 1e-12);
  EXPECT_NEAR(nw.z, t1.z + t2.z, 1e-12);
  double angleSum = 0.0;
  int emitted = 0;
  EXPECT_TRUE(PolygonCorners<NormalWeighting::Angle>(4, rel, 1.0f,
    [&](int, const Vec3<float>& c)
    {
      angleSum += std::sqrt(Dot(Cast<double>(c), Cast<double>(c)));
      ++emitted;
    }));
  EXPECT_EQ(emitted, 4);
  EXPECT_NEAR(angleSum, 2.0 * 3.14159265358979, 1e-5); // interior angles of a quad
  // A degenerate polygon (all points collinear) emits nothing.
  const std::vector<Vec3<double>> line = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } };
  EXPECT_FALSE(PolygonCorners<NormalWeighting::Area>(
    4, [&](int i) { return Sub(line[i], line[0]); }, 1.0f, [&](int, const Vec3<float>&) {}));
}

TEST(NormalsCore, FinalizeHandlesCancellationAndOverflow)
{
  const float fb[3] = { 0, 0, 1 };
  float out[3];
  const float zero[3] = { 0, 0, 0 };
  EXPECT_FALSE(FinalizeNormal(zero, 0.0f, fb, out));
  EXPECT_EQ(out[2], 1.0f);
  // Two opposite contributions of L1 norm 2 each cancel exactly.
  EXPECT_FALSE(FinalizeNormal(zero, 4.0f, fb, out));
  // Rounding residue far below the contributions' size is cancellation too.
  const float residue[3] = { 1e-7f, 0, 0 };
  EXPECT_FALSE(FinalizeNormal(residue, 4.0f, fb, out));
  // Huge sums normalise without overflow.
  const float huge[3] = { 3e38f, 3e38f, 0 };
  EXPECT_TRUE(FinalizeNormal(huge, 3.4e38f, fb, out));
  EXPECT_NEAR(out[0], 0.70710678f, 1e-7);
  EXPECT_NEAR(out[1], 0.70710678f, 1e-7);
  const float tiny[3] = { 1e-44f, 0, 0 };
  EXPECT_TRUE(FinalizeNormal(tiny, 1e-44f, fb, out));
  EXPECT_EQ(out[0], 1.0f);
}

#if VTKSHADING_CORE_SSE2
namespace
{
// Deterministic pseudo-random floats in [-1, 1).
struct Rng
{
  uint64_t S = 0x853c49e6748fea9bull;
  float Next()
  {
    S ^= S << 13;
    S ^= S >> 7;
    S ^= S << 17;
    return static_cast<float>(S >> 40) / 8388608.0f - 1.0f;
  }
};
bool SameBits(float a, float b)
{
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}
}

TEST(NormalsCore, SSETwinsGiveTheScalarBits)
{
  Rng rng;
  int mismatches = 0, precise = 0;
  for (int i = 0; i < 200000; ++i)
  {
    Vec3<float> p[3];
    for (auto& q : p)
    {
      q = { rng.Next(), rng.Next(), rng.Next() };
    }
    switch (i % 5)
    {
      case 1: // needle
        p[2] = { p[1].x + 1e-6f * p[2].x, p[1].y + 1e-6f * p[2].y, p[1].z };
        break;
      case 2: // tiny and huge scales
        for (auto& q : p)
        {
          q = Scale(q, (i & 8) ? 1e-15f : 1e15f);
        }
        break;
      case 3: // degenerate
        p[2] = p[1];
        break;
      default:
        break;
    }
    for (NormalWeighting w : kAll)
    {
      Corner ref[3];
      const bool ok = TriangleCorners(w, p[0], p[1], p[2], 1.0f, ref);
      const __m128 l0 = _mm_set_ps(0.f, p[0].z, p[0].y, p[0].x);
      const __m128 l1 = _mm_set_ps(0.f, p[1].z, p[1].y, p[1].x);
      const __m128 l2 = _mm_set_ps(0.f, p[2].z, p[2].y, p[2].x);
      __m128 v[3];
      bool okS = false;
      switch (w)
      {
        case NormalWeighting::Uniform:
          okS = sse::TriangleCorners<NormalWeighting::Uniform>(l0, l1, l2, 1.0f, v);
          break;
        case NormalWeighting::Area:
          okS = sse::TriangleCorners<NormalWeighting::Area>(l0, l1, l2, 1.0f, v);
          break;
        case NormalWeighting::Angle:
          okS = sse::TriangleCorners<NormalWeighting::Angle>(l0, l1, l2, 1.0f, v);
          break;
        case NormalWeighting::Max:
          okS = sse::TriangleCorners<NormalWeighting::Max>(l0, l1, l2, 1.0f, v);
          break;
      }
      ASSERT_EQ(ok, okS);
      if (!ok)
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        alignas(16) float lanes[4];
        _mm_store_ps(lanes, v[k]);
        mismatches += !SameBits(lanes[0], ref[k].x) + !SameBits(lanes[1], ref[k].y) +
          !SameBits(lanes[2], ref[k].z) + !SameBits(lanes[3], ref[k].l1);
      }
      precise += (i % 5) != 0 ? 1 : 0;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(precise, 0);
}

namespace
{
// The batched kernels of one instruction set, called through plain functions: the kernels are
// force-inlined and the AVX ones may only be inlined into AVX code.
struct SSEKernels
{
  static constexpr int N = sse::kLanes;
  static const char* Name() { return "SSE2"; }
  static bool Available() { return true; }
  template <NormalWeighting W>
  static int Corners(const float* rows[][3], int n, float scale, Corner out[][3])
  {
    return sse::TriangleCornersBatch<W>([&](int i, int k) { return rows[i][k]; }, n, scale, out);
  }
  static int Finalize(const double* acc, const float fb[3], float* out)
  {
    return sse::FinalizeBatch(acc, fb, out);
  }
};
#if VTKSHADING_CORE_AVX
struct AVXKernels
{
  static constexpr int N = avx::kLanes;
  static const char* Name() { return "AVX"; }
  static bool Available() { return HasAVX(); }
  template <NormalWeighting W>
  __attribute__((target("avx"))) static int Corners(
    const float* rows[][3], int n, float scale, Corner out[][3])
  {
    return avx::TriangleCornersBatch<W>([&](int i, int k) { return rows[i][k]; }, n, scale, out);
  }
  __attribute__((target("avx"))) static int Finalize(
    const double* acc, const float fb[3], float* out)
  {
    return avx::FinalizeBatch(acc, fb, out);
  }
};
#endif

// K's batch kernel for weighting w.
template <typename K>
int BatchCorners(NormalWeighting w, const float* rows[][3], int n, float scale, Corner out[][3])
{
  switch (w)
  {
    case NormalWeighting::Uniform:
      return K::template Corners<NormalWeighting::Uniform>(rows, n, scale, out);
    case NormalWeighting::Area:
      return K::template Corners<NormalWeighting::Area>(rows, n, scale, out);
    case NormalWeighting::Angle:
      return K::template Corners<NormalWeighting::Angle>(rows, n, scale, out);
    case NormalWeighting::Max:
      return K::template Corners<NormalWeighting::Max>(rows, n, scale, out);
  }
  return 0;
}

// A batch of triangles, one per lane, gives each one's scalar bits, whatever their mix:
// well-shaped, needles and extreme scales (the precise path), degenerate; batches of 1 to N.
template <typename K>
void CheckBatchesGiveTheScalarBits()
{
  ASSERT_TRUE(K::Available()) << K::Name();
  constexpr int N = K::N;
  Rng rng;
  int mismatches = 0, lanes = 0, fallbacks = 0;
  for (int batch = 0; batch < 40000; ++batch)
  {
    const int n = 1 + batch % N;
    Vec3<float> p[N][3];
    alignas(16) float stored[N][3][4]; // 4 readable floats per point
    const float* rows[N][3];
    for (int i = 0; i < n; ++i)
    {
      for (auto& q : p[i])
      {
        q = { rng.Next(), rng.Next(), rng.Next() };
      }
      const int kind = (batch * 7 + i * 3) % 6;
      if (kind == 1) // needle
      {
        p[i][2] = { p[i][1].x + 1e-6f * p[i][2].x, p[i][1].y + 1e-6f * p[i][2].y, p[i][1].z };
      }
      else if (kind == 2) // tiny or huge
      {
        for (auto& q : p[i])
        {
          q = Scale(q, (batch & 8) ? 1e-15f : 1e15f);
        }
      }
      else if (kind == 3) // degenerate
      {
        p[i][2] = p[i][1];
      }
      fallbacks += kind >= 1 && kind <= 3 ? 1 : 0;
      for (int k = 0; k < 3; ++k)
      {
        stored[i][k][0] = p[i][k].x;
        stored[i][k][1] = p[i][k].y;
        stored[i][k][2] = p[i][k].z;
        stored[i][k][3] = rng.Next(); // another point's coordinate: must not matter
        rows[i][k] = stored[i][k];
      }
    }
    for (NormalWeighting w : kAll)
    {
      alignas(32) Corner got[N][3];
      const int mask = BatchCorners<K>(w, rows, n, 0.5f, got);
      ASSERT_EQ(mask >> n, 0);
      const bool same = w == NormalWeighting::Uniform || w == NormalWeighting::Area;
      for (int i = 0; i < n; ++i)
      {
        Corner ref[3];
        const bool okRef = TriangleCorners(w, p[i][0], p[i][1], p[i][2], 0.5f, ref);
        ASSERT_EQ((mask >> i) & 1, okRef ? 1 : 0);
        ++lanes;
        for (int k = 0; okRef && k < 3; ++k)
        {
          const Corner& c = got[i][same ? 0 : k];
          mismatches += !SameBits(c.x, ref[k].x) + !SameBits(c.y, ref[k].y) +
            !SameBits(c.z, ref[k].z) + !SameBits(c.l1, ref[k].l1);
        }
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << K::Name();
  EXPECT_GT(lanes, 100000);
  EXPECT_GT(fallbacks, 10000);
}

// N sums (doubles, rounded to float as the scalar path does) finalized at once give the scalar
// bits, the same fallbacks, and finite output, over huge, tiny, cancelling and empty sums.
template <typename K>
void CheckFinalizeGivesTheScalarBits()
{
  ASSERT_TRUE(K::Available()) << K::Name();
  constexpr int N = K::N;
  Rng rng;
  const float fb[3] = { 0.f, 0.6f, 0.8f };
  int mismatches = 0, fallbacks = 0, fallbacksS = 0;
  for (int i = 0; i < 100000; ++i)
  {
    alignas(32) double acc[4 * N];
    for (int k = 0; k < N; ++k)
    {
      const double scale = (k % 4 == 1) ? 1e-30 : (k % 4 == 2 ? 1e30 : 1.0);
      // Doubles between floats: the rounding to float is part of what is compared.
      const double jitter = 1.0 + 1e-9 * rng.Next();
      acc[4 * k] = rng.Next() * scale * jitter;
      acc[4 * k + 1] = rng.Next() * scale * jitter;
      acc[4 * k + 2] = rng.Next() * scale;
      acc[4 * k + 3] =
        ((i + k) % 7 == 0) ? 0.0 : std::fabs(rng.Next()) * scale * ((i % 3) ? 3. : 1e7);
    }
    if (i % 11 == 0)
    {
      acc[0] = acc[1] = acc[2] = 0.0;
    }
    float out[3 * N];
    fallbacksS += K::Finalize(acc, fb, out);
    for (int k = 0; k < N; ++k)
    {
      const float sum[3] = { static_cast<float>(acc[4 * k]), static_cast<float>(acc[4 * k + 1]),
        static_cast<float>(acc[4 * k + 2]) };
      float ref[3];
      fallbacks += FinalizeNormal(sum, static_cast<float>(acc[4 * k + 3]), fb, ref) ? 0 : 1;
      for (int j = 0; j < 3; ++j)
      {
        mismatches += !SameBits(out[3 * k + j], ref[j]);
        EXPECT_TRUE(std::isfinite(out[3 * k + j]));
      }
    }
  }
  EXPECT_EQ(mismatches, 0) << K::Name();
  EXPECT_EQ(fallbacks, fallbacksS);
  EXPECT_GT(fallbacks, 0);
}
} // namespace

TEST(NormalsCore, SSEBatchesGiveTheScalarBits)
{
  CheckBatchesGiveTheScalarBits<SSEKernels>();
}
TEST(NormalsCore, SSEFinalizeGivesTheScalarBits)
{
  CheckFinalizeGivesTheScalarBits<SSEKernels>();
}
#if VTKSHADING_CORE_AVX
// The AVX kernels run only where the CPU has AVX; there the same checks must hold. (Every
// x86-64 machine this project builds and tests on has AVX; a test that could not run would
// fail here rather than pass.)
TEST(NormalsCore, AVXBatchesGiveTheScalarBits)
{
  CheckBatchesGiveTheScalarBits<AVXKernels>();
}
TEST(NormalsCore, AVXFinalizeGivesTheScalarBits)
{
  CheckFinalizeGivesTheScalarBits<AVXKernels>();
}
#endif
#endif
