// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingNormalsCoreBatch.txx
 * @brief  The batched kernels of the normals core, written once for any SIMD width: a batch of
 *         triangles one per lane (TriangleCornersBatch), the accumulation loop over a range of
 *         triangles (AccumulateTriangles) and the normalisation of a block of sums
 *         (FinalizeSums). Lane by lane they perform the scalar kernels' operations in the same
 *         order, so they give the same bits (TestNormalsCore checks it).
 *
 * No include guard: vtkShadingNormalsCoreSIMD.h includes this file once per instruction set,
 * inside that set's namespace (sse, avx2) and under its target pragma, after defining `Pack`,
 * the set's lanes and the few operations that are not plain arithmetic (GCC's vector operators
 * give + - * / on the register types).
 */

using V = Pack::V;
constexpr int kLanes = Pack::N;

VTKSHADING_HOT V Abs(V v)
{
  return Pack::And(v, Pack::AbsMask());
}
VTKSHADING_HOT V Select(V mask, V a, V b)
{
  return Pack::Or(Pack::And(mask, a), Pack::AndNot(mask, b));
}
/// AtanUnit on every lane (same operations).
VTKSHADING_HOT V AtanUnit(V t)
{
  const V u = Pack::Max(t * t, Pack::Set1(1e-8f));
  const V u2 = u * u, u4 = u2 * u2;
  auto lin = [&](float a, float b) { return Pack::Set1(a) - Pack::Set1(b) * u; };
  const V q01 = lin(9.999999864e-01f, 3.333309424e-01f);
  const V q23 = lin(1.999305809e-01f, 1.420715916e-01f);
  const V q45 = lin(1.065476354e-01f, 7.533840671e-02f);
  const V q67 = lin(4.304115585e-02f, 1.628403701e-02f);
  const V r03 = q01 + q23 * u2;
  const V r47 = q45 + q67 * u2;
  const V hi = r47 + Pack::Set1(2.903796104e-03f) * u4;
  return t * (r03 + hi * u4);
}
/// Atan2NonNegative(y, x) on every lane, for y > 0.
VTKSHADING_HOT V Atan2Positive(V y, V x)
{
  const V ax = Abs(x);
  const V hi = Pack::Max(ax, y);
  const V lo = Pack::Min(y, ax);
  V r = AtanUnit(lo / hi);
  r = Select(Pack::Greater(y, ax), Pack::Set1(1.57079632679489662f) - r, r);
  r = Select(Pack::Greater(Pack::Zero(), x), Pack::Set1(kPiF) - r, r);
  return r;
}
/// Dot() and L1()'s summation order, lane by lane.
VTKSHADING_HOT V Dot3(V ux, V uy, V uz, V vx, V vy, V vz)
{
  return (ux * vx + uy * vy) + uz * vz;
}

/**
 * TriangleCorners for n <= kLanes triangles at once, one per lane. row(i, k) points at corner
 * k of triangle i (x, y, z and one more readable float). Writes out[i][k], the update of
 * triangle i's corner k (only out[i][0] when the three are equal: Uniform and Area), and
 * returns the mask of the triangles that contribute (bit i clear: a degenerate face). A lane
 * the float path cannot resolve (a sliver, an extreme edge ratio, a degenerate face) goes
 * through the scalar TriangleCorners, which takes the double-precision path.
 */
template <NormalWeighting W, typename Row>
VTKSHADING_HOT int TriangleCornersBatch(const Row& row, int n, float scale, Corner out[][3])
{
  V x[3], y[3], z[3];
  for (int k = 0; k < 3; ++k)
  {
    Pack::LoadXYZ(row, n, k, x[k], y[k], z[k]);
  }
  const V ax = x[1] - x[0], ay = y[1] - y[0], az = z[1] - z[0];
  const V bx = x[2] - x[0], by = y[2] - y[0], bz = z[2] - z[0];
  V cx = ay * bz - az * by;
  V cy = az * bx - ax * bz;
  V cz = ax * by - ay * bx;
  const V cc = Dot3(cx, cy, cz, cx, cy, cz);
  const V aa = Dot3(ax, ay, az, ax, ay, az), bb = Dot3(bx, by, bz, bx, by, bz);
  const V thr = Pack::Set1(static_cast<float>(kIllConditioned * kIllConditioned));
  // The float path's test: cc > thr aa bb and finite (and, for Max, a finite positive
  // 1/(aa bb ee)).
  V good = Pack::And(Pack::Greater(cc, thr * aa * bb), Pack::LessEqual(cc, Pack::Set1(FLT_MAX)));
  const V ex = x[2] - x[1], ey = y[2] - y[1], ez = z[2] - z[1];
  V w[3] = { Pack::Set1(1.0f), Pack::Set1(1.0f), Pack::Set1(1.0f) }; // corner weights
  if (W == NormalWeighting::Uniform || W == NormalWeighting::Angle)
  {
    const V len = Pack::Sqrt(Select(good, cc, Pack::Set1(1.0f)));
    const V inv = Pack::Set1(1.0f) / len;
    cx = cx * inv;
    cy = cy * inv;
    cz = cz * inv;
    if (W == NormalWeighting::Angle)
    {
      w[0] = Atan2Positive(len, Dot3(ax, ay, az, bx, by, bz));
      w[1] = Atan2Positive(len, -Dot3(ax, ay, az, ex, ey, ez));
      w[2] = Atan2Positive(len, Dot3(bx, by, bz, ex, ey, ez));
    }
  }
  else
  {
    const V s = Pack::Set1(W == NormalWeighting::Area ? 0.5f * scale : scale);
    cx = cx * s;
    cy = cy * s;
    cz = cz * s;
    if (W == NormalWeighting::Max)
    {
      const V ee = Dot3(ex, ey, ez, ex, ey, ez);
      const V inv = Pack::Set1(1.0f) / (aa * bb * ee);
      good = Pack::And(good,
        Pack::And(Pack::Greater(inv, Pack::Zero()), Pack::LessEqual(inv, Pack::Set1(FLT_MAX))));
      w[0] = ee * inv;
      w[1] = bb * inv;
      w[2] = aa * inv;
    }
  }
  const V lv = (Abs(cx) + Abs(cy)) + Abs(cz);
  constexpr bool same = W == NormalWeighting::Uniform || W == NormalWeighting::Area;
  for (int k = 0; k < (same ? 1 : 3); ++k)
  {
    Pack::StoreRows(cx * w[k], cy * w[k], cz * w[k], lv * w[k], &out[0][k].x, 12);
  }
  const int all = (1 << n) - 1;
  int mask = Pack::MoveMask(good) & all;
  for (int i = 0; i < n; ++i)
  {
    if (!(mask & (1 << i)))
    {
      const float *r0 = row(i, 0), *r1 = row(i, 1), *r2 = row(i, 2);
      const Vec3<float> p0{ r0[0], r0[1], r0[2] }, p1{ r1[0], r1[1], r1[2] },
        p2{ r2[0], r2[1], r2[2] };
      mask |= vtkShadingCore::TriangleCorners<W>(p0, p1, p2, scale, out[i]) ? 1 << i : 0;
    }
  }
  return mask;
}

/**
 * The corners of a batch of n triangles (row as in TriangleCornersBatch) added to their sums
 * (target(i, k), 4 doubles each). Returns the degenerate faces among those whose first(i) is
 * set.
 */
template <NormalWeighting W, typename Row, typename Target, typename First>
VTKSHADING_HOT int64_t AddBatch(
  const Row& row, const Target& target, const First& first, int n, float scale)
{
  constexpr bool same = W == NormalWeighting::Uniform || W == NormalWeighting::Area;
  alignas(32) Corner out[kLanes][3];
  const int mask = TriangleCornersBatch<W>(row, n, scale, out);
  int64_t degenerate = 0;
  for (int i = 0; i < n; ++i)
  {
    degenerate += !(mask & (1 << i)) && first(i) ? 1 : 0;
  }
  // Corner by corner across the batch: consecutive triangles share points, so adding a
  // triangle's three corners in a row would chain the read-modify-writes of a shared sum.
  for (int k = 0; k < 3; ++k)
  {
    for (int i = 0; i < n; ++i)
    {
      if (mask & (1 << i))
      {
        Pack::AddCorner(target(i, k), &out[i][same ? 0 : k].x);
      }
    }
  }
  return degenerate;
}

/**
 * Adds the corners of triangles [t0, t1) of `conn` (3 ids each) that belong to the block's
 * points to their sums, in cell order, kLanes triangles per batch. Returns the degenerate faces
 * whose first corner is a point of the block (so each is counted once). `interior`: every
 * corner of the range is a point of the block and none is the last point (the ids then go
 * straight to the batches).
 */
template <NormalWeighting W, bool Prefetch, typename TIdT>
int64_t AccumulateTriangles(
  const TIdT* conn, int64_t t0, int64_t t1, bool interior, const BlockTriangles& blk)
{
  const int64_t b0 = blk.Begin, bn = blk.Size;
  int64_t degenerate = 0;
  if (interior)
  {
    const float* pts = blk.Pts;
    double* acc = blk.Acc;
    int64_t t = t0;
    for (; t < t1; t += kLanes)
    {
      const TIdT* tri = conn + 3 * t;
      auto row = [=](int i, int k) { return pts + 3 * tri[3 * i + k]; };
      auto target = [=](int i, int k) { return acc + 4 * (tri[3 * i + k] - b0); };
      auto first = [](int) { return true; };
      if (t + kLanes <= t1)
      {
        degenerate += AddBatch<W>(row, target, first, kLanes, blk.Scale);
      }
      else
      {
        degenerate += AddBatch<W>(row, target, first, static_cast<int>(t1 - t), blk.Scale);
      }
    }
    return degenerate;
  }
  const float* rows[kLanes][3];
  double* targets[kLanes][3];
  bool firsts[kLanes];
  auto row = [&](int i, int k) { return rows[i][k]; };
  auto target = [&](int i, int k) { return targets[i][k]; };
  auto first = [&](int i) { return firsts[i]; };
  int pending = 0;
  for (int64_t t = t0; t < t1; ++t)
  {
    const TIdT* tri = conn + 3 * t;
    if (Prefetch && t + kPrefetchTriangles < t1)
    {
      PrefetchTriangle(tri + 3 * kPrefetchTriangles, blk);
    }
    const int64_t id[3] = { tri[0], tri[1], tri[2] };
    bool in[3];
    for (int k = 0; k < 3; ++k)
    {
      in[k] = static_cast<uint64_t>(id[k] - b0) < static_cast<uint64_t>(bn);
    }
    if (!(in[0] | in[1] | in[2]))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      rows[pending][k] =
        blk.SafeLoads || id[k] != blk.LastPoint ? blk.Pts + 3 * id[k] : blk.LastRow;
      // Corners outside the block go to the sink slot at index bn (never read): no branches.
      targets[pending][k] = blk.Acc + 4 * (in[k] ? id[k] - b0 : bn);
    }
    firsts[pending] = in[0];
    if (++pending == kLanes)
    {
      degenerate += AddBatch<W>(row, target, first, kLanes, blk.Scale);
      pending = 0;
    }
  }
  if (pending > 0)
  {
    degenerate += AddBatch<W>(row, target, first, pending, blk.Scale);
  }
  return degenerate;
}

/**
 * FinalizeNormal for kLanes consecutive sums (x, y, z, l1 in double each, 32-byte aligned),
 * writing 3 kLanes packed floats. Returns the number of fallbacks.
 */
VTKSHADING_HOT int FinalizeBatch(const double* acc, const float fallback[3], float* out)
{
  V X, Y, Z, L;
  Pack::LoadSums(acc, X, Y, Z, L);
  const V ax = Abs(X), ay = Abs(Y), az = Abs(Z);
  V m = Pack::Max(Pack::Max(ax, ay), az);
  const V ok = Pack::And(Pack::Greater(L, Pack::Zero()),
    Pack::And(Pack::Greater(m, Pack::Set1(kCancelF) * L), Pack::LessEqual(m, Pack::Set1(FLT_MAX))));
  const V tiny = Pack::Greater(Pack::Set1(kTinySum), m);
  const V boost = Select(tiny, Pack::Set1(kTinyBoost), Pack::Set1(1.0f));
  // Multiply only the tiny lanes (x * 1 is exact, so this matches the scalar branch).
  X = X * boost;
  Y = Y * boost;
  Z = Z * boost;
  m = m * boost;
  // Lanes that fall back divide by 1 instead of a possible 0.
  const V r = Pack::Set1(1.0f) / Select(ok, m, Pack::Set1(1.0f));
  const V sx = X * r, sy = Y * r, sz = Z * r;
  const V len2 = Select(ok, (sx * sx + sy * sy) + sz * sz, Pack::Set1(1.0f));
  const V inv = Pack::Set1(1.0f) / Pack::Sqrt(len2);
  Pack::StoreNormals(Select(ok, sx * inv, Pack::Set1(fallback[0])),
    Select(ok, sy * inv, Pack::Set1(fallback[1])), Select(ok, sz * inv, Pack::Set1(fallback[2])),
    out);
  return kLanes - __builtin_popcount(static_cast<unsigned>(Pack::MoveMask(ok)));
}

/**
 * The n sums of a block (FinalizeBatch kLanes at a time, FinalizeNormal for the rest) as unit
 * normals or the fallback, 3 floats each. Returns the fallbacks.
 */
inline int64_t FinalizeSums(const double* acc, int64_t n, const float fallback[3], float* out)
{
  int64_t fallbacks = 0, i = 0;
  for (; i + kLanes <= n; i += kLanes)
  {
    fallbacks += FinalizeBatch(acc + 4 * i, fallback, out + 3 * i);
  }
  for (; i < n; ++i)
  {
    const double* a = acc + 4 * i;
    const float sum[3] = { static_cast<float>(a[0]), static_cast<float>(a[1]),
      static_cast<float>(a[2]) };
    fallbacks += FinalizeNormal(sum, static_cast<float>(a[3]), fallback, out + 3 * i) ? 0 : 1;
  }
  return fallbacks;
}
