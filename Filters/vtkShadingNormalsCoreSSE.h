// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingNormalsCoreSSE.h
 * @brief  The SSE2 twins of vtkShadingNormalsCore.h's per-triangle and finalize kernels: the
 *         same operations in the same order, so the same bits (TestNormalsCore checks it), on
 *         one triangle's registers (TriangleCorners), on four triangles one per lane
 *         (TriangleCorners4), and on four accumulators (FinalizeNormals4). Included by
 *         vtkShadingNormalsCore.h; empty without SSE2.
 */
#ifndef vtkShadingNormalsCoreSSE_h
#define vtkShadingNormalsCoreSSE_h

#include "vtkShadingNormalsCore.h"

#if VTKSHADING_CORE_SSE2
namespace vtkShadingCore
{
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

} // namespace vtkShadingCore
#endif

#endif
