// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingNormalsCore.h
 * @brief  VTK-free math of face and vertex normals (the shading core of Filters/).
 *
 * Everything that decides a normal lives here, so that vtkVertexNormals, the CPU reference
 * renderer, the study and the unit tests all use the same arithmetic.
 *
 * A vertex normal is the normalised sum of per-corner contributions of the faces around it:
 *
 *   Uniform  c = n_f                          (the seed's N_v = sum N_i / |sum N_i|)
 *   Area     c = A_f n_f                      (weight proportional to the face area)
 *   Angle    c = theta_k n_f                  (Thuermer & Wuethrich 1998, theta_k = corner angle)
 *   Max      c = (a x b) / (|a|^2 |b|^2)      (Max 1999, a, b the two corner edges; exact on
 * spheres)
 *
 * Numerical rules (see the hard-case tests):
 * - every threshold is relative (a face is degenerate when |a x b| <= kDegenerate |a||b|), so the
 *   result does not change when the mesh is translated or scaled;
 * - ill-conditioned faces (slivers, sin(angle) < 1/16) are recomputed in double, with fused
 *   multiply-adds for the thinnest, so needles and caps get the normal of the stored triangle;
 * - a degenerate face contributes nothing; a vertex without a usable sum (no faces, only degenerate
 *   faces, or contributions that cancel) gets the caller's fallback normal.
 */
#ifndef vtkShadingNormalsCore_h
#define vtkShadingNormalsCore_h

#include <cfloat>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__) && !defined(VTKSHADING_NO_SIMD)
#include <emmintrin.h>
#include <xmmintrin.h>
#define VTKSHADING_CORE_SSE2 1
#else
#define VTKSHADING_CORE_SSE2 0
#endif

// The per-triangle kernels must be inlined into their loops (they are small and hot).
#if defined(__GNUC__)
#define VTKSHADING_HOT inline __attribute__((always_inline))
#else
#define VTKSHADING_HOT inline
#endif

namespace vtkShadingCore
{

enum class NormalWeighting : int
{
  Uniform = 0,
  Area = 1,
  Angle = 2,
  Max = 3
};

inline const char* NormalWeightingName(NormalWeighting w)
{
  switch (w)
  {
    case NormalWeighting::Uniform:
      return "Uniform";
    case NormalWeighting::Area:
      return "Area";
    case NormalWeighting::Angle:
      return "Angle";
    case NormalWeighting::Max:
      return "Max";
  }
  return "Unknown";
}

/// pi in double and in float (the angle weights and their SSE kernel).
constexpr double kPi = 3.14159265358979323846;
constexpr float kPiF = 3.14159265358979324f;
/// sin(angle) below which a face is recomputed in double precision (float error ~ eps/sin).
constexpr double kIllConditioned = 1.0 / 16.0;
/// |a x b| <= kDegenerate * |a| |b| (computed in double) marks a face with no usable normal.
constexpr double kDegenerate = 64.0 * DBL_EPSILON;
/// A vertex whose largest sum component is <= kCancelF * sum |c_i|_1 has contributions that cancel.
constexpr float kCancelF = 32.0f * FLT_EPSILON;
/// Sums whose largest component is below kTinySum are multiplied by kTinyBoost (exact) first.
constexpr float kTinySum = 8.67361738e-19f; // 2^-60
constexpr float kTinyBoost = 1.8446744e19f; // 2^64

template <typename T>
struct Vec3
{
  T x, y, z;
};

template <typename T>
inline Vec3<T> Sub(const Vec3<T>& a, const Vec3<T>& b)
{
  return { a.x - b.x, a.y - b.y, a.z - b.z };
}
template <typename T>
inline Vec3<T> Cross(const Vec3<T>& a, const Vec3<T>& b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
template <typename T>
inline T Dot(const Vec3<T>& a, const Vec3<T>& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename T>
inline Vec3<T> Scale(const Vec3<T>& a, T s)
{
  return { a.x * s, a.y * s, a.z * s };
}
template <typename T>
inline T L1(const Vec3<T>& a)
{
  return std::fabs(a.x) + std::fabs(a.y) + std::fabs(a.z);
}
template <typename To, typename From>
inline Vec3<To> Cast(const Vec3<From>& a)
{
  return { static_cast<To>(a.x), static_cast<To>(a.y), static_cast<To>(a.z) };
}

/// One corner's update of a vertex sum: the contribution and its L1 norm (for cancellation tests).
struct Corner : Vec3<float>
{
  float l1;
};

/// A corner from a contribution vector (its L1 norm computed as (|x| + |y|) + |z|).
inline Corner MakeCorner(const Vec3<float>& v)
{
  return { { v.x, v.y, v.z }, L1(v) };
}

/// The corner w * v of a vector v whose L1 norm lv is known: L1 becomes lv * w (w >= 0).
inline Corner ScaledCorner(const Vec3<float>& v, float lv, float w)
{
  return { { v.x * w, v.y * w, v.z * w }, lv * w };
}

/// atan(t) for t in [0, 1]: odd minimax polynomial of degree 17 (|error| <= 1.2e-7 in exact
/// arithmetic). As evaluated, measured against atan in double over 2e7 points (uniform on
/// [0, 1] and log-uniform down to 1e-12): at most 1.7e-7 rad and 2.2e-7 relative, under 2
/// float ulps (Horner's scheme gave 1.2e-7 and 1.6e-7).
///
/// Estrin's scheme in u = t^2 (4 multiply-add levels instead of Horner's 8: the angle weights'
/// latency). u is floored at 1e-8 so that no power of it is denormal (and slow): below that the
/// higher terms are under half a float ulp of the constant term, so p rounds to the same float.
VTKSHADING_HOT float AtanUnit(float t)
{
  const float u = std::max(t * t, 1e-8f);
  const float u2 = u * u, u4 = u2 * u2;
  const float q01 = 9.999999864e-01f - 3.333309424e-01f * u;
  const float q23 = 1.999305809e-01f - 1.420715916e-01f * u;
  const float q45 = 1.065476354e-01f - 7.533840671e-02f * u;
  const float q67 = 4.304115585e-02f - 1.628403701e-02f * u;
  const float r03 = q01 + q23 * u2;
  const float r47 = q45 + q67 * u2;
  return t * (r03 + (r47 + 2.903796104e-03f * u4) * u4);
}

/// atan2(y, x) for y >= 0 (an angle in [0, pi]); (0, 0) gives 0.
VTKSHADING_HOT float Atan2NonNegative(float y, float x)
{
  const float ax = std::fabs(x);
  const float hi = ax > y ? ax : y;
  const float lo = ax > y ? y : ax;
  if (!(hi > 0.0f))
  {
    return 0.0f;
  }
  float r = AtanUnit(lo / hi);
  if (y > ax)
  {
    r = 1.57079632679489662f - r;
  }
  if (x < 0.0f)
  {
    r = kPiF - r;
  }
  return r;
}

/// a*b - c*d with one rounding (Kahan's algorithm on fused multiply-adds).
inline double DiffOfProducts(double a, double b, double c, double d)
{
  const double w = c * d;
  const double e = std::fma(-c, d, w);
  const double f = std::fma(a, b, -w);
  return f + e;
}

/// Cross product accurate to a few ulps of the result even when a and b are nearly parallel.
inline Vec3<double> CrossAccurate(const Vec3<double>& a, const Vec3<double>& b)
{
  return { DiffOfProducts(a.y, b.z, a.z, b.y), DiffOfProducts(a.z, b.x, a.x, b.z),
    DiffOfProducts(a.x, b.y, a.y, b.x) };
}

/**
 * Double-precision corner contributions, for faces the float path cannot resolve.
 * Edges are differences of the input points taken in double (exact for float input, and for
 * nearby double points by Sterbenz's lemma); below sin = 1e-8 the cross product uses fused
 * multiply-adds so even a 1e-12 rad needle gets the normal of the triangle as stored.
 */
template <NormalWeighting W>
inline bool TriangleCornersPrecise(const Vec3<double>& a, const Vec3<double>& b,
  const Vec3<double>& e, float scale, Vec3<float> out[3])
{
  const double aa = Dot(a, a), bb = Dot(b, b);
  Vec3<double> c = Cross(a, b);
  double cc = Dot(c, c);
  if (cc < 1e-16 * aa * bb)
  {
    c = CrossAccurate(a, b);
    cc = Dot(c, c);
  }
  if (!(cc > kDegenerate * kDegenerate * aa * bb) || !std::isfinite(cc))
  {
    return false;
  }
  const double len = std::sqrt(cc);
  switch (W)
  {
    case NormalWeighting::Uniform:
    case NormalWeighting::Angle:
    {
      const Vec3<float> n = Cast<float>(Scale(c, 1.0 / len));
      if (W == NormalWeighting::Uniform)
      {
        out[0] = out[1] = out[2] = n;
        return true;
      }
      out[0] = Scale(n, static_cast<float>(std::atan2(len, Dot(a, b))));
      out[1] = Scale(n, static_cast<float>(std::atan2(len, -Dot(a, e))));
      out[2] = Scale(n, static_cast<float>(std::atan2(len, Dot(b, e))));
      return true;
    }
    case NormalWeighting::Area:
    {
      out[0] = out[1] = out[2] = Cast<float>(Scale(c, 0.5 * static_cast<double>(scale)));
      return true;
    }
    case NormalWeighting::Max:
    {
      const double ee = Dot(e, e);
      const Vec3<double> cs = Scale(c, static_cast<double>(scale));
      out[0] = Cast<float>(Scale(cs, 1.0 / (aa * bb)));
      out[1] = Cast<float>(Scale(cs, 1.0 / (aa * ee)));
      out[2] = Cast<float>(Scale(cs, 1.0 / (bb * ee)));
      return true;
    }
  }
  return false;
}

/**
 * Corner contributions of one triangle (p0, p1, p2): float arithmetic for well-shaped faces,
 * TriangleCornersPrecise for slivers (sin of the angle at p0 below kIllConditioned) and for
 * extreme edge-length ratios. `scale` multiplies Area contributions (1/D^2) and Max
 * contributions (D^2), where D is a length of the mesh, so that sums stay far from float
 * overflow and underflow; sums are normalised later, so it does not change directions.
 * Returns false for a degenerate face (it contributes nothing).
 */
template <NormalWeighting W, typename PT>
VTKSHADING_HOT bool TriangleCorners(
  const Vec3<PT>& p0, const Vec3<PT>& p1, const Vec3<PT>& p2, float scale, Corner out[3])
{
  const Vec3<float> a = Cast<float>(Sub(p1, p0));
  const Vec3<float> b = Cast<float>(Sub(p2, p0));
  const Vec3<float> c = Cross(a, b);
  const float cc = Dot(c, c);
  const float aa = Dot(a, a);
  const float bb = Dot(b, b);
  const float thr = static_cast<float>(kIllConditioned * kIllConditioned);
  bool precise = !(cc > thr * aa * bb) || !std::isfinite(cc);
  Vec3<float> e{ 0.f, 0.f, 0.f };
  float ee = 0.f, inv = 0.f;
  if (!precise && W == NormalWeighting::Max)
  {
    e = Cast<float>(Sub(p2, p1));
    ee = Dot(e, e);
    inv = 1.0f / (aa * bb * ee);
    precise = !std::isfinite(inv) || !(inv > 0.0f);
  }
  if (precise)
  {
    const Vec3<double> d0 = Cast<double>(p0), d1 = Cast<double>(p1), d2 = Cast<double>(p2);
    Vec3<float> v[3];
    if (!TriangleCornersPrecise<W>(Sub(d1, d0), Sub(d2, d0), Sub(d2, d1), scale, v))
    {
      return false;
    }
    out[0] = MakeCorner(v[0]);
    out[1] = MakeCorner(v[1]);
    out[2] = MakeCorner(v[2]);
    return true;
  }
  switch (W)
  {
    case NormalWeighting::Uniform:
    {
      out[0] = out[1] = out[2] = MakeCorner(Scale(c, 1.0f / std::sqrt(cc)));
      return true;
    }
    case NormalWeighting::Area:
    {
      out[0] = out[1] = out[2] = MakeCorner(Scale(c, 0.5f * scale));
      return true;
    }
    case NormalWeighting::Angle:
    {
      const float len = std::sqrt(cc);
      const Vec3<float> n = Scale(c, 1.0f / len);
      const Vec3<float> e12 = Cast<float>(Sub(p2, p1));
      // |edge_i x edge_j| = |c| at every corner; the dot products give each corner's cosine side.
      const float ln = L1(n);
      out[0] = ScaledCorner(n, ln, Atan2NonNegative(len, Dot(a, b)));
      out[1] = ScaledCorner(n, ln, Atan2NonNegative(len, -Dot(a, e12)));
      out[2] = ScaledCorner(n, ln, Atan2NonNegative(len, Dot(b, e12)));
      return true;
    }
    case NormalWeighting::Max:
    {
      // c/(|a|^2|b|^2) at corner 0, c/(|a|^2|e|^2) at 1, c/(|b|^2|e|^2) at 2: one division.
      const Vec3<float> cs = Scale(c, scale);
      const float lc = L1(cs);
      out[0] = ScaledCorner(cs, lc, ee * inv);
      out[1] = ScaledCorner(cs, lc, bb * inv);
      out[2] = ScaledCorner(cs, lc, aa * inv);
      return true;
    }
  }
  return false;
}

/// Runtime-dispatched form of TriangleCorners (for tests and non-critical callers).
template <typename PT>
inline bool TriangleCorners(NormalWeighting w, const Vec3<PT>& p0, const Vec3<PT>& p1,
  const Vec3<PT>& p2, float scale, Corner out[3])
{
  switch (w)
  {
    case NormalWeighting::Uniform:
      return TriangleCorners<NormalWeighting::Uniform>(p0, p1, p2, scale, out);
    case NormalWeighting::Area:
      return TriangleCorners<NormalWeighting::Area>(p0, p1, p2, scale, out);
    case NormalWeighting::Angle:
      return TriangleCorners<NormalWeighting::Angle>(p0, p1, p2, scale, out);
    case NormalWeighting::Max:
      return TriangleCorners<NormalWeighting::Max>(p0, p1, p2, scale, out);
  }
  return false;
}

/**
 * Newell's normal of a polygon given by `n` points (relative to the first point, in double):
 * twice the area vector for a planar polygon, robust for non-planar and concave ones.
 * `rel(i)` must return point i minus point 0 as Vec3<double>.
 */
template <typename RelFn>
inline Vec3<double> NewellNormal(int n, RelFn rel)
{
  Vec3<double> s{ 0.0, 0.0, 0.0 };
  Vec3<double> prev = rel(n - 1);
  for (int i = 0; i < n; ++i)
  {
    const Vec3<double> cur = rel(i);
    s.x += (prev.y - cur.y) * (prev.z + cur.z);
    s.y += (prev.z - cur.z) * (prev.x + cur.x);
    s.z += (prev.x - cur.x) * (prev.y + cur.y);
    prev = cur;
  }
  return s;
}

/**
 * Corner contributions of a polygon with n >= 3 points, consistent with the triangle rules:
 * Uniform: unit Newell normal; Area: area vector; Angle: unit normal times the interior angle
 * (reflex corners get angles above pi); Max: the corner's own (a x b)/(|a|^2|b|^2).
 * Calls emit(i, contribution) for each corner with a usable contribution. Returns false when the
 * polygon is degenerate (no corner emitted).
 */
template <NormalWeighting W, typename RelFn, typename EmitFn>
inline bool PolygonCorners(int n, RelFn rel, float scale, EmitFn emit)
{
  const Vec3<double> nw = NewellNormal(n, rel);
  const double len = std::sqrt(Dot(nw, nw));
  // Relative degeneracy: compare with the squared extent of the polygon.
  double ext2 = 0.0;
  for (int i = 1; i < n; ++i)
  {
    const Vec3<double> r = rel(i);
    const double d = Dot(r, r);
    ext2 = d > ext2 ? d : ext2;
  }
  if (!(len > kDegenerate * ext2) || !std::isfinite(len))
  {
    return false;
  }
  const Vec3<double> unit = Scale(nw, 1.0 / len);
  bool any = false;
  for (int i = 0; i < n; ++i)
  {
    Vec3<double> c;
    if (W == NormalWeighting::Uniform)
    {
      c = unit;
    }
    else if (W == NormalWeighting::Area)
    {
      c = Scale(nw, 0.5 * static_cast<double>(scale));
    }
    else
    {
      const Vec3<double> pi = rel(i);
      const Vec3<double> a = Sub(rel((i + 1) % n), pi);
      const Vec3<double> b = Sub(rel((i + n - 1) % n), pi);
      const Vec3<double> x = Cross(a, b);
      const double aa = Dot(a, a), bb = Dot(b, b);
      if (!(aa > 0.0) || !(bb > 0.0))
      {
        continue; // repeated point: this corner has no angle
      }
      if (W == NormalWeighting::Angle)
      {
        double ang = std::atan2(Dot(x, unit), Dot(a, b));
        if (ang < 0.0)
        {
          ang += 2.0 * kPi;
        }
        c = Scale(unit, ang);
      }
      else
      {
        c = Scale(x, static_cast<double>(scale) / (aa * bb));
      }
    }
    const Vec3<float> cf = Cast<float>(c);
    if (std::isfinite(cf.x) && std::isfinite(cf.y) && std::isfinite(cf.z))
    {
      emit(i, cf);
      any = true;
    }
  }
  return any;
}

/**
 * Turns an accumulated sum into a unit normal, in float. `l1sum` is the sum of the L1 norms of
 * the contributions. Returns false (and writes the fallback) when there is no usable direction:
 * no contributions, or a sum whose largest component is below kCancel times l1sum (faces that
 * cancel). The sum is pre-scaled by its largest component (after an exact 2^64 boost for tiny
 * sums), so neither huge nor denormal sums overflow or underflow. FinalizeNormals4 is the SSE
 * twin and gives the same bits.
 */
VTKSHADING_HOT bool FinalizeNormal(
  const float sum[3], float l1sum, const float fallback[3], float out[3])
{
  float x = sum[0], y = sum[1], z = sum[2];
  const float ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
  const float mxy = ax > ay ? ax : ay;
  float m = mxy > az ? mxy : az;
  if (!(l1sum > 0.0f) || !(m > kCancelF * l1sum) || !(m <= FLT_MAX))
  {
    out[0] = fallback[0];
    out[1] = fallback[1];
    out[2] = fallback[2];
    return false;
  }
  if (m < kTinySum)
  {
    x *= kTinyBoost;
    y *= kTinyBoost;
    z *= kTinyBoost;
    m *= kTinyBoost;
  }
  const float r = 1.0f / m;
  const float sx = x * r, sy = y * r, sz = z * r;
  const float inv = 1.0f / std::sqrt(sx * sx + sy * sy + sz * sz);
  out[0] = sx * inv;
  out[1] = sy * inv;
  out[2] = sz * inv;
  return true;
}

#if VTKSHADING_CORE_SSE2
namespace sse
{
VTKSHADING_HOT __m128 Abs(__m128 v)
{
  return _mm_and_ps(v, _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff)));
}
/// (v0 + v1) + v2, the summation order of Dot() and L1().
VTKSHADING_HOT float Sum3(__m128 v)
{
  const float x = _mm_cvtss_f32(v);
  const float y = _mm_cvtss_f32(_mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 1, 1, 1)));
  const float z = _mm_cvtss_f32(_mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 2, 2, 2)));
  return (x + y) + z;
}
VTKSHADING_HOT float Dot(__m128 a, __m128 b)
{
  return Sum3(_mm_mul_ps(a, b));
}
/// Lanes 0..2 of the cross product, computed with the same operations as Cross().
VTKSHADING_HOT __m128 Cross(__m128 a, __m128 b)
{
  const __m128 ayzx = _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 0, 2, 1));
  const __m128 bzxy = _mm_shuffle_ps(b, b, _MM_SHUFFLE(3, 1, 0, 2));
  const __m128 azxy = _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 1, 0, 2));
  const __m128 byzx = _mm_shuffle_ps(b, b, _MM_SHUFFLE(3, 0, 2, 1));
  return _mm_sub_ps(_mm_mul_ps(ayzx, bzxy), _mm_mul_ps(azxy, byzx));
}
/// (v.x, v.y, v.z, L1(v)): the accumulator update of one contribution.
VTKSHADING_HOT __m128 WithL1(__m128 v)
{
  const __m128 l = _mm_set1_ps(Sum3(Abs(v)));
  const __m128 t = _mm_shuffle_ps(v, l, _MM_SHUFFLE(0, 0, 2, 2));
  return _mm_shuffle_ps(v, t, _MM_SHUFFLE(2, 0, 1, 0));
}
/// AtanUnit on four lanes (same operations).
VTKSHADING_HOT __m128 AtanUnit(__m128 t)
{
  const __m128 u = _mm_max_ps(_mm_mul_ps(t, t), _mm_set1_ps(1e-8f));
  const __m128 u2 = _mm_mul_ps(u, u), u4 = _mm_mul_ps(u2, u2);
  auto lin = [&](float a, float b)
  { return _mm_sub_ps(_mm_set1_ps(a), _mm_mul_ps(_mm_set1_ps(b), u)); };
  const __m128 q01 = lin(9.999999864e-01f, 3.333309424e-01f);
  const __m128 q23 = lin(1.999305809e-01f, 1.420715916e-01f);
  const __m128 q45 = lin(1.065476354e-01f, 7.533840671e-02f);
  const __m128 q67 = lin(4.304115585e-02f, 1.628403701e-02f);
  const __m128 r03 = _mm_add_ps(q01, _mm_mul_ps(q23, u2));
  const __m128 r47 = _mm_add_ps(q45, _mm_mul_ps(q67, u2));
  const __m128 hi = _mm_add_ps(r47, _mm_mul_ps(_mm_set1_ps(2.903796104e-03f), u4));
  return _mm_mul_ps(t, _mm_add_ps(r03, _mm_mul_ps(hi, u4)));
}
VTKSHADING_HOT __m128 Select(__m128 mask, __m128 a, __m128 b)
{
  return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
}
/// Atan2NonNegative(y, x) per lane, for y > 0.
VTKSHADING_HOT __m128 Atan2Positive(__m128 y, __m128 x)
{
  const __m128 ax = Abs(x);
  const __m128 hi = _mm_max_ps(ax, y);
  const __m128 lo = _mm_min_ps(y, ax);
  __m128 r = AtanUnit(_mm_div_ps(lo, hi));
  r = Select(_mm_cmpgt_ps(y, ax), _mm_sub_ps(_mm_set1_ps(1.57079632679489662f), r), r);
  r = Select(_mm_cmplt_ps(x, _mm_setzero_ps()), _mm_sub_ps(_mm_set1_ps(kPiF), r), r);
  return r;
}

/**
 * TriangleCorners for float points held in SSE registers (lane 3 ignored). Writes the three
 * accumulator updates (contribution, L1) and returns false for a degenerate face. Gives the same
 * bits as the scalar TriangleCorners on the same points (a unit test checks it).
 */
template <NormalWeighting W>
VTKSHADING_HOT bool TriangleCorners(__m128 p0, __m128 p1, __m128 p2, float scale, __m128 out[3])
{
  const __m128 a = _mm_sub_ps(p1, p0);
  const __m128 b = _mm_sub_ps(p2, p0);
  const __m128 c = Cross(a, b);
  const float cc = Dot(c, c);
  const float aa = Dot(a, a);
  const float bb = Dot(b, b);
  const float thr = static_cast<float>(kIllConditioned * kIllConditioned);
  bool precise = !(cc > thr * aa * bb) || !std::isfinite(cc);
  __m128 e = _mm_setzero_ps();
  float ee = 0.f, inv = 0.f;
  if (!precise && W == NormalWeighting::Max)
  {
    e = _mm_sub_ps(p2, p1);
    ee = Dot(e, e);
    inv = 1.0f / (aa * bb * ee);
    precise = !std::isfinite(inv) || !(inv > 0.0f);
  }
  if (precise)
  {
    // Slivers and extreme edge ratios (rare): the scalar code takes the same decision and its
    // double-precision path gives the corners.
    alignas(16) float q[3][4];
    _mm_store_ps(q[0], p0);
    _mm_store_ps(q[1], p1);
    _mm_store_ps(q[2], p2);
    Corner c[3];
    if (!vtkShadingCore::TriangleCorners<W>(Vec3<float>{ q[0][0], q[0][1], q[0][2] },
          Vec3<float>{ q[1][0], q[1][1], q[1][2] }, Vec3<float>{ q[2][0], q[2][1], q[2][2] }, scale,
          c))
    {
      return false;
    }
    for (int k = 0; k < 3; ++k)
    {
      out[k] = _mm_set_ps(c[k].l1, c[k].z, c[k].y, c[k].x);
    }
    return true;
  }
  switch (W)
  {
    case NormalWeighting::Uniform:
    {
      out[0] = out[1] = out[2] = WithL1(_mm_mul_ps(c, _mm_set1_ps(1.0f / std::sqrt(cc))));
      return true;
    }
    case NormalWeighting::Area:
    {
      out[0] = out[1] = out[2] = WithL1(_mm_mul_ps(c, _mm_set1_ps(0.5f * scale)));
      return true;
    }
    case NormalWeighting::Angle:
    {
      const float len = std::sqrt(cc);
      const __m128 n = _mm_mul_ps(c, _mm_set1_ps(1.0f / len));
      const __m128 e12 = _mm_sub_ps(p2, p1);
      // Lane 3 is unused; x = len there keeps it away from denormals.
      const __m128 x = _mm_set_ps(len, Dot(b, e12), -Dot(a, e12), Dot(a, b));
      const __m128 t = Atan2Positive(_mm_set1_ps(len), x);
      const __m128 nl = WithL1(n); // (n, L1(n)): one multiply per corner scales both
      out[0] = _mm_mul_ps(nl, _mm_shuffle_ps(t, t, _MM_SHUFFLE(0, 0, 0, 0)));
      out[1] = _mm_mul_ps(nl, _mm_shuffle_ps(t, t, _MM_SHUFFLE(1, 1, 1, 1)));
      out[2] = _mm_mul_ps(nl, _mm_shuffle_ps(t, t, _MM_SHUFFLE(2, 2, 2, 2)));
      return true;
    }
    case NormalWeighting::Max:
    {
      const __m128 cs = WithL1(_mm_mul_ps(c, _mm_set1_ps(scale)));
      out[0] = _mm_mul_ps(cs, _mm_set1_ps(ee * inv));
      out[1] = _mm_mul_ps(cs, _mm_set1_ps(bb * inv));
      out[2] = _mm_mul_ps(cs, _mm_set1_ps(aa * inv));
      return true;
    }
  }
  return false;
}

/**
 * TriangleCorners for up to four triangles at once, one per lane (structure of arrays): lane by
 * lane the same operations, so the same bits (a unit test checks it), with the dot products,
 * square roots, divisions and arctangents shared by four triangles. p[i][k] is corner k of
 * triangle i < n (lane 3 ignored). A
 * lane the float path cannot resolve (a sliver, an extreme edge ratio, a degenerate face) goes
 * through TriangleCorners, which takes the double-precision path. emit(i, c) gets each
 * triangle's three updates c, or nullptr for a degenerate face (the caller adds them where they
 * belong, without a round trip through memory).
 */
template <NormalWeighting W, typename Emit>
VTKSHADING_HOT void TriangleCorners4(const __m128 p[][3], int n, float scale, Emit&& emit)
{
  __m128 x[3], y[3], z[3];
  for (int k = 0; k < 3; ++k)
  {
    __m128 r0 = p[0][k], r1 = p[n > 1 ? 1 : 0][k], r2 = p[n > 2 ? 2 : 0][k],
           r3 = p[n > 3 ? 3 : 0][k];
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    x[k] = r0;
    y[k] = r1;
    z[k] = r2;
  }
  // Dot() and L1()'s summation order, lane by lane.
  auto dot = [](__m128 ux, __m128 uy, __m128 uz, __m128 vx, __m128 vy, __m128 vz)
  { return _mm_add_ps(_mm_add_ps(_mm_mul_ps(ux, vx), _mm_mul_ps(uy, vy)), _mm_mul_ps(uz, vz)); };
  const __m128 ax = _mm_sub_ps(x[1], x[0]), ay = _mm_sub_ps(y[1], y[0]),
               az = _mm_sub_ps(z[1], z[0]);
  const __m128 bx = _mm_sub_ps(x[2], x[0]), by = _mm_sub_ps(y[2], y[0]),
               bz = _mm_sub_ps(z[2], z[0]);
  __m128 cx = _mm_sub_ps(_mm_mul_ps(ay, bz), _mm_mul_ps(az, by));
  __m128 cy = _mm_sub_ps(_mm_mul_ps(az, bx), _mm_mul_ps(ax, bz));
  __m128 cz = _mm_sub_ps(_mm_mul_ps(ax, by), _mm_mul_ps(ay, bx));
  const __m128 cc = dot(cx, cy, cz, cx, cy, cz);
  const __m128 aa = dot(ax, ay, az, ax, ay, az), bb = dot(bx, by, bz, bx, by, bz);
  const __m128 thr = _mm_set1_ps(static_cast<float>(kIllConditioned * kIllConditioned));
  // The float path's test: cc > thr aa bb and finite (and, for Max, a finite positive 1/(aa bb
  // ee)).
  __m128 good = _mm_and_ps(
    _mm_cmpgt_ps(cc, _mm_mul_ps(_mm_mul_ps(thr, aa), bb)), _mm_cmple_ps(cc, _mm_set1_ps(FLT_MAX)));
  const __m128 ex = _mm_sub_ps(x[2], x[1]), ey = _mm_sub_ps(y[2], y[1]),
               ez = _mm_sub_ps(z[2], z[1]);
  __m128 w[3] = { _mm_set1_ps(1.0f), _mm_set1_ps(1.0f), _mm_set1_ps(1.0f) }; // corner weights
  if (W == NormalWeighting::Uniform || W == NormalWeighting::Angle)
  {
    const __m128 len = _mm_sqrt_ps(Select(good, cc, _mm_set1_ps(1.0f)));
    const __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), len);
    cx = _mm_mul_ps(cx, inv);
    cy = _mm_mul_ps(cy, inv);
    cz = _mm_mul_ps(cz, inv);
    if (W == NormalWeighting::Angle)
    {
      w[0] = Atan2Positive(len, dot(ax, ay, az, bx, by, bz));
      w[1] = Atan2Positive(len, _mm_xor_ps(dot(ax, ay, az, ex, ey, ez), _mm_set1_ps(-0.0f)));
      w[2] = Atan2Positive(len, dot(bx, by, bz, ex, ey, ez));
    }
  }
  else
  {
    const __m128 s = _mm_set1_ps(W == NormalWeighting::Area ? 0.5f * scale : scale);
    cx = _mm_mul_ps(cx, s);
    cy = _mm_mul_ps(cy, s);
    cz = _mm_mul_ps(cz, s);
    if (W == NormalWeighting::Max)
    {
      const __m128 ee = dot(ex, ey, ez, ex, ey, ez);
      const __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), _mm_mul_ps(_mm_mul_ps(aa, bb), ee));
      good = _mm_and_ps(good,
        _mm_and_ps(_mm_cmpgt_ps(inv, _mm_setzero_ps()), _mm_cmple_ps(inv, _mm_set1_ps(FLT_MAX))));
      w[0] = _mm_mul_ps(ee, inv);
      w[1] = _mm_mul_ps(bb, inv);
      w[2] = _mm_mul_ps(aa, inv);
    }
  }
  __m128 lv = _mm_add_ps(_mm_add_ps(Abs(cx), Abs(cy)), Abs(cz));
  _MM_TRANSPOSE4_PS(cx, cy, cz, lv); // cx..lv: each lane's (v, L1(v))
  const __m128 v[4] = { cx, cy, cz, lv };
  alignas(16) float wk[3][4];
  for (int k = 0; k < 3; ++k)
  {
    _mm_store_ps(wk[k], w[k]);
  }
  const int mask = _mm_movemask_ps(good);
  for (int i = 0; i < n; ++i)
  {
    __m128 c[3];
    if (!(mask & (1 << i)))
    {
      emit(i, TriangleCorners<W>(p[i][0], p[i][1], p[i][2], scale, c) ? c : nullptr);
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      c[k] = W == NormalWeighting::Uniform || W == NormalWeighting::Area
        ? v[i]
        : _mm_mul_ps(v[i], _mm_set1_ps(wk[k][i]));
    }
    emit(i, c);
  }
}

/**
 * FinalizeNormal for four consecutive accumulators (x, y, z, l1 each, 16-byte aligned), writing
 * 12 packed floats. Returns the number of fallbacks.
 */
VTKSHADING_HOT int FinalizeNormals4(const float* acc, const float fallback[3], float* out)
{
  __m128 X = _mm_load_ps(acc), Y = _mm_load_ps(acc + 4), Z = _mm_load_ps(acc + 8),
         L = _mm_load_ps(acc + 12);
  _MM_TRANSPOSE4_PS(X, Y, Z, L);
  const __m128 ax = Abs(X), ay = Abs(Y), az = Abs(Z);
  __m128 m = _mm_max_ps(_mm_max_ps(ax, ay), az);
  const __m128 ok = _mm_and_ps(_mm_cmpgt_ps(L, _mm_setzero_ps()),
    _mm_and_ps(_mm_cmpgt_ps(m, _mm_mul_ps(_mm_set1_ps(kCancelF), L)),
      _mm_cmple_ps(m, _mm_set1_ps(FLT_MAX))));
  const __m128 tiny = _mm_cmplt_ps(m, _mm_set1_ps(kTinySum));
  const __m128 boost = Select(tiny, _mm_set1_ps(kTinyBoost), _mm_set1_ps(1.0f));
  // Multiply only the tiny lanes (x * 1 is exact, so this matches the scalar branch).
  X = _mm_mul_ps(X, boost);
  Y = _mm_mul_ps(Y, boost);
  Z = _mm_mul_ps(Z, boost);
  m = _mm_mul_ps(m, boost);
  // Lanes that fall back divide by 1 instead of a possible 0.
  const __m128 safeM = Select(ok, m, _mm_set1_ps(1.0f));
  const __m128 r = _mm_div_ps(_mm_set1_ps(1.0f), safeM);
  const __m128 sx = _mm_mul_ps(X, r), sy = _mm_mul_ps(Y, r), sz = _mm_mul_ps(Z, r);
  __m128 len2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(sx, sx), _mm_mul_ps(sy, sy)), _mm_mul_ps(sz, sz));
  len2 = Select(ok, len2, _mm_set1_ps(1.0f));
  const __m128 inv = _mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(len2));
  __m128 nx = Select(ok, _mm_mul_ps(sx, inv), _mm_set1_ps(fallback[0]));
  __m128 ny = Select(ok, _mm_mul_ps(sy, inv), _mm_set1_ps(fallback[1]));
  __m128 nz = Select(ok, _mm_mul_ps(sz, inv), _mm_set1_ps(fallback[2]));
  __m128 nw = _mm_setzero_ps();
  _MM_TRANSPOSE4_PS(nx, ny, nz, nw);
  // nx..nw now hold (x_i, y_i, z_i, 0) for the four points; pack them into 12 floats.
  const __m128 t0 = _mm_shuffle_ps(nx, ny, _MM_SHUFFLE(0, 0, 2, 2));
  const __m128 r0 = _mm_shuffle_ps(nx, t0, _MM_SHUFFLE(2, 0, 1, 0));
  const __m128 r1 = _mm_shuffle_ps(ny, nz, _MM_SHUFFLE(1, 0, 2, 1));
  const __m128 t2 = _mm_shuffle_ps(nz, nw, _MM_SHUFFLE(0, 0, 2, 2));
  const __m128 r2 = _mm_shuffle_ps(t2, nw, _MM_SHUFFLE(2, 1, 2, 0));
  _mm_storeu_ps(out, r0);
  _mm_storeu_ps(out + 4, r1);
  _mm_storeu_ps(out + 8, r2);
  // Number of clear bits in the 4-bit mask (no POPCNT on baseline x86-64).
  return static_cast<int>((0x0112122312232334ull >> (4 * _mm_movemask_ps(ok))) & 0xF);
}
} // namespace sse
#endif

} // namespace vtkShadingCore

#endif
