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

/// pi in double and in float (the angle weights and their SIMD kernels).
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
 * sums), so neither huge nor denormal sums overflow or underflow. FinalizeBatch is the SIMD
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

} // namespace vtkShadingCore

// The SIMD twins of the kernels above (same bits): SSE2, and AVX where the CPU has it.
#include "vtkShadingNormalsCoreSIMD.h" // IWYU pragma: export

#endif
