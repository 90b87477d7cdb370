// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingNormalsCoreSIMD.h
 * @brief  The SIMD twins of vtkShadingNormalsCore.h's per-triangle and finalize kernels: the
 *         same operations in the same order, so the same bits (TestNormalsCore checks it).
 *
 * - sse:  SSE2, the x86-64 baseline: one triangle's registers (TriangleCorners), and the
 *         batched kernels of vtkShadingNormalsCoreBatch.txx four lanes wide;
 * - avx:  the batched kernels eight lanes wide, compiled for AVX (GCC's target pragma) and
 *         called only where the CPU has it (HasAVX()); the rest of the library stays SSE2.
 *
 * Included by vtkShadingNormalsCore.h; empty without SSE2.
 */
#ifndef vtkShadingNormalsCoreSIMD_h
#define vtkShadingNormalsCoreSIMD_h

#include "vtkShadingNormalsCore.h"

#if VTKSHADING_CORE_SSE2
#include <immintrin.h>

// The eight-lane kernels need GCC's target pragma (and x86).
#if defined(__GNUC__) && !defined(__clang__) && (defined(__x86_64__) || defined(__i386__))
#define VTKSHADING_CORE_AVX 1
#else
#define VTKSHADING_CORE_AVX 0
#endif

namespace vtkShadingCore
{
// The batched kernels store corners as 4 floats (x, y, z, l1).
static_assert(sizeof(Corner) == 4 * sizeof(float), "Corner must be 4 packed floats");

/**
 * The sums of one block of points, [Begin, Begin + Size): Acc + 4 i holds point Begin + i's
 * (x, y, z, l1) in double, 32-byte aligned, and Acc + 4 Size is a sink slot that takes the
 * corners of other points (never read).
 */
struct BlockTriangles
{
  const float* Pts;     // x y z per point
  const float* LastRow; // the last point's x y z and a 0, read instead of it when !SafeLoads
  int64_t LastPoint;
  bool SafeLoads; // no triangle of the range uses the last point
  int64_t Begin, Size;
  double* Acc;
  float Scale;
};

/// Prefetch distance (triangles) when point ids jump around memory (poor locality).
constexpr int64_t kPrefetchTriangles = 12;

/**
 * Random point ids: fetch the points and sums of a later triangle now, so the cache misses
 * overlap instead of queueing (prefetches of foreign addresses are harmless).
 */
template <typename TIdT>
VTKSHADING_HOT void PrefetchTriangle(const TIdT* far, const BlockTriangles& blk)
{
  for (int k = 0; k < 3; ++k)
  {
    const int64_t id = far[k];
    _mm_prefetch(reinterpret_cast<const char*>(blk.Pts + 3 * id), _MM_HINT_T0);
    if (static_cast<uint64_t>(id - blk.Begin) < static_cast<uint64_t>(blk.Size))
    {
      _mm_prefetch(reinterpret_cast<const char*>(blk.Acc + 4 * (id - blk.Begin)), _MM_HINT_T0);
    }
  }
}

namespace sse
{
/// Four lanes of SSE2.
struct Pack
{
  using V = __m128;
  static constexpr int N = 4;
  static VTKSHADING_HOT V Set1(float v) { return _mm_set1_ps(v); }
  static VTKSHADING_HOT V Zero() { return _mm_setzero_ps(); }
  static VTKSHADING_HOT V AbsMask() { return _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff)); }
  static VTKSHADING_HOT V And(V a, V b) { return _mm_and_ps(a, b); }
  static VTKSHADING_HOT V Or(V a, V b) { return _mm_or_ps(a, b); }
  static VTKSHADING_HOT V AndNot(V mask, V b) { return _mm_andnot_ps(mask, b); }
  static VTKSHADING_HOT V Max(V a, V b) { return _mm_max_ps(a, b); }
  static VTKSHADING_HOT V Min(V a, V b) { return _mm_min_ps(a, b); }
  static VTKSHADING_HOT V Greater(V a, V b) { return _mm_cmpgt_ps(a, b); }
  static VTKSHADING_HOT V LessEqual(V a, V b) { return _mm_cmple_ps(a, b); }
  static VTKSHADING_HOT V Sqrt(V a) { return _mm_sqrt_ps(a); }
  static VTKSHADING_HOT int MoveMask(V a) { return _mm_movemask_ps(a); }
  /// x, y, z of corner k of triangles 0..n-1 (row(i, k): 4 readable floats; the lanes past n
  /// repeat triangle 0).
  template <typename Row>
  static VTKSHADING_HOT void LoadXYZ(const Row& row, int n, int k, V& x, V& y, V& z)
  {
    V r0 = _mm_loadu_ps(row(0, k)), r1 = _mm_loadu_ps(row(n > 1 ? 1 : 0, k)),
      r2 = _mm_loadu_ps(row(n > 2 ? 2 : 0, k)), r3 = _mm_loadu_ps(row(n > 3 ? 3 : 0, k));
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    x = r0;
    y = r1;
    z = r2;
  }
  /// Lane i's (a, b, c, d) to base + i stride (16-byte aligned).
  static VTKSHADING_HOT void StoreRows(V a, V b, V c, V d, float* base, int stride)
  {
    _MM_TRANSPOSE4_PS(a, b, c, d);
    _mm_store_ps(base, a);
    _mm_store_ps(base + stride, b);
    _mm_store_ps(base + 2 * stride, c);
    _mm_store_ps(base + 3 * stride, d);
  }
  /// A corner update (x, y, z, l1 floats) added to a sum (4 doubles, 16-byte aligned).
  static VTKSHADING_HOT void AddCorner(double* q, const float* c) { AddCorner(q, _mm_load_ps(c)); }
  static VTKSHADING_HOT void AddCorner(double* q, __m128 v)
  {
    _mm_store_pd(q, _mm_add_pd(_mm_load_pd(q), _mm_cvtps_pd(v)));
    _mm_store_pd(q + 2, _mm_add_pd(_mm_load_pd(q + 2), _mm_cvtps_pd(_mm_movehl_ps(v, v))));
  }
  /// Four sums (x, y, z, l1 doubles each) rounded to float, one lane per sum.
  static VTKSHADING_HOT void LoadSums(const double* acc, V& x, V& y, V& z, V& l)
  {
    V r[4];
    for (int j = 0; j < 4; ++j)
    {
      r[j] = _mm_movelh_ps(
        _mm_cvtpd_ps(_mm_load_pd(acc + 4 * j)), _mm_cvtpd_ps(_mm_load_pd(acc + 4 * j + 2)));
    }
    _MM_TRANSPOSE4_PS(r[0], r[1], r[2], r[3]);
    x = r[0];
    y = r[1];
    z = r[2];
    l = r[3];
  }
  /// Four normals (one per lane) as 12 packed floats.
  static VTKSHADING_HOT void StoreNormals(V nx, V ny, V nz, float* out)
  {
    V nw = _mm_setzero_ps();
    _MM_TRANSPOSE4_PS(nx, ny, nz, nw);
    // nx..nw now hold (x_i, y_i, z_i, 0) for the four points; pack them into 12 floats.
    const V t0 = _mm_shuffle_ps(nx, ny, _MM_SHUFFLE(0, 0, 2, 2));
    const V t2 = _mm_shuffle_ps(nz, nw, _MM_SHUFFLE(0, 0, 2, 2));
    _mm_storeu_ps(out, _mm_shuffle_ps(nx, t0, _MM_SHUFFLE(2, 0, 1, 0)));
    _mm_storeu_ps(out + 4, _mm_shuffle_ps(ny, nz, _MM_SHUFFLE(1, 0, 2, 1)));
    _mm_storeu_ps(out + 8, _mm_shuffle_ps(t2, nw, _MM_SHUFFLE(2, 1, 2, 0)));
  }
};

#include "vtkShadingNormalsCoreBatch.txx"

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

} // namespace sse

#if VTKSHADING_CORE_AVX
/// Whether this CPU (and its OS) runs the avx kernels.
inline bool HasAVX()
{
  return __builtin_cpu_supports("avx") != 0;
}

#pragma GCC push_options
#pragma GCC target("avx")
namespace avx
{
/// Eight lanes of AVX. A 256-bit register is two 128-bit halves; the transposes work within
/// each half, so lane i < 4 comes from row i and lane i + 4 from row i + 4.
struct Pack
{
  using V = __m256;
  static constexpr int N = 8;
  static VTKSHADING_HOT V Set1(float v) { return _mm256_set1_ps(v); }
  static VTKSHADING_HOT V Zero() { return _mm256_setzero_ps(); }
  static VTKSHADING_HOT V AbsMask() { return _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff)); }
  static VTKSHADING_HOT V And(V a, V b) { return _mm256_and_ps(a, b); }
  static VTKSHADING_HOT V Or(V a, V b) { return _mm256_or_ps(a, b); }
  static VTKSHADING_HOT V AndNot(V mask, V b) { return _mm256_andnot_ps(mask, b); }
  static VTKSHADING_HOT V Max(V a, V b) { return _mm256_max_ps(a, b); }
  static VTKSHADING_HOT V Min(V a, V b) { return _mm256_min_ps(a, b); }
  static VTKSHADING_HOT V Greater(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
  static VTKSHADING_HOT V LessEqual(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
  static VTKSHADING_HOT V Sqrt(V a) { return _mm256_sqrt_ps(a); }
  static VTKSHADING_HOT int MoveMask(V a) { return _mm256_movemask_ps(a); }
  /// Rows j and j + 4 as the two halves of one register.
  static VTKSHADING_HOT V Halves(__m128 lo, __m128 hi)
  {
    return _mm256_insertf128_ps(_mm256_castps128_ps256(lo), hi, 1);
  }
  /// The 4 x 4 transpose within each half.
  static VTKSHADING_HOT void Transpose(V& a, V& b, V& c, V& d)
  {
    const V t0 = _mm256_unpacklo_ps(a, b), t1 = _mm256_unpacklo_ps(c, d);
    const V t2 = _mm256_unpackhi_ps(a, b), t3 = _mm256_unpackhi_ps(c, d);
    a = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(1, 0, 1, 0));
    b = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(3, 2, 3, 2));
    c = _mm256_shuffle_ps(t2, t3, _MM_SHUFFLE(1, 0, 1, 0));
    d = _mm256_shuffle_ps(t2, t3, _MM_SHUFFLE(3, 2, 3, 2));
  }
  template <typename Row>
  static VTKSHADING_HOT void LoadXYZ(const Row& row, int n, int k, V& x, V& y, V& z)
  {
    V r[4];
    for (int j = 0; j < 4; ++j)
    {
      r[j] =
        Halves(_mm_loadu_ps(row(j < n ? j : 0, k)), _mm_loadu_ps(row(j + 4 < n ? j + 4 : 0, k)));
    }
    Transpose(r[0], r[1], r[2], r[3]);
    x = r[0];
    y = r[1];
    z = r[2];
  }
  static VTKSHADING_HOT void StoreRows(V a, V b, V c, V d, float* base, int stride)
  {
    Transpose(a, b, c, d);
    const V r[4] = { a, b, c, d };
    for (int j = 0; j < 4; ++j)
    {
      _mm_store_ps(base + j * stride, _mm256_castps256_ps128(r[j]));
      _mm_store_ps(base + (j + 4) * stride, _mm256_extractf128_ps(r[j], 1));
    }
  }
  /// A corner update (4 floats, 16-byte aligned) added to a sum (4 doubles, 32-byte aligned).
  static VTKSHADING_HOT void AddCorner(double* q, const float* c)
  {
    _mm256_store_pd(q, _mm256_add_pd(_mm256_load_pd(q), _mm256_cvtps_pd(_mm_load_ps(c))));
  }
  static VTKSHADING_HOT void LoadSums(const double* acc, V& x, V& y, V& z, V& l)
  {
    V r[4];
    for (int j = 0; j < 4; ++j)
    {
      r[j] = Halves(_mm256_cvtpd_ps(_mm256_load_pd(acc + 4 * j)),
        _mm256_cvtpd_ps(_mm256_load_pd(acc + 4 * (j + 4))));
    }
    Transpose(r[0], r[1], r[2], r[3]);
    x = r[0];
    y = r[1];
    z = r[2];
    l = r[3];
  }
  /// Eight normals as 24 packed floats: SSE's packing within each half, then the halves.
  static VTKSHADING_HOT void StoreNormals(V nx, V ny, V nz, float* out)
  {
    V nw = _mm256_setzero_ps();
    Transpose(nx, ny, nz, nw);
    const V t0 = _mm256_shuffle_ps(nx, ny, _MM_SHUFFLE(0, 0, 2, 2));
    const V t2 = _mm256_shuffle_ps(nz, nw, _MM_SHUFFLE(0, 0, 2, 2));
    const V r[3] = { _mm256_shuffle_ps(nx, t0, _MM_SHUFFLE(2, 0, 1, 0)),
      _mm256_shuffle_ps(ny, nz, _MM_SHUFFLE(1, 0, 2, 1)),
      _mm256_shuffle_ps(t2, nw, _MM_SHUFFLE(2, 1, 2, 0)) };
    for (int j = 0; j < 3; ++j)
    {
      _mm_storeu_ps(out + 4 * j, _mm256_castps256_ps128(r[j]));
      _mm_storeu_ps(out + 12 + 4 * j, _mm256_extractf128_ps(r[j], 1));
    }
  }
};

#include "vtkShadingNormalsCoreBatch.txx"
} // namespace avx
#pragma GCC pop_options
#endif

} // namespace vtkShadingCore
#endif

#endif
