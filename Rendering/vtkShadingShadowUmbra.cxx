// SPDX-License-Identifier: BSD-3-Clause
// ShadowCulling's converse proof: cells all of whose shadow rays an opaque closed mesh blocks
// (see vtkShadingShadowCulling.h).
#include "vtkShadingShadowCulling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace vtkShadingCore
{

namespace
{
bool Finite(const glm::dvec3& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// The point of triangle (a, b, c) nearest to p (by the regions of the triangle's plane).
glm::dvec3 Nearest(
  const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return a;
  }
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    return a + (d1 / (d1 - d3)) * ab;
  }
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
  {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

// The parity of the crossings of the ray o + t d (t > 0) with the triangles: 1 or 0, or -1 when
// a crossing is too near an edge, a corner, the origin or grazing to count with certainty.
int CrossingParity(const std::vector<glm::dvec3>& points,
  const std::vector<glm::u32vec3>& triangles, const glm::dvec3& o, const glm::dvec3& d)
{
  int parity = 0;
  for (const glm::u32vec3& t : triangles)
  {
    const glm::dvec3 &a = points[t.x], e1 = points[t.y] - a, e2 = points[t.z] - a;
    const glm::dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    const double scale = glm::length(e1) * glm::length(e2);
    const glm::dvec3 s = o - a;
    const glm::dvec3 q = glm::cross(s, e1);
    if (!(std::fabs(det) > 1e-7 * scale))
    {
      return -1; // (nearly) parallel to a triangle's plane: unsure
    }
    const double u = glm::dot(s, p) / det, v = glm::dot(d, q) / det, w = glm::dot(e2, q) / det;
    constexpr double tol = 1e-7;
    if (u < -tol || v < -tol || u + v > 1.0 + tol || w < -tol)
    {
      continue; // clearly missed
    }
    if (u <= tol || v <= tol || u + v >= 1.0 - tol || w <= tol)
    {
      return -1; // on an edge, a corner or at the origin: unsure
    }
    parity ^= 1;
  }
  return parity;
}

// Coincident corners are one vertex (a seam split for its normals is still closed). A
// coordinate within 1e-9 of the mesh's magnitude of 0 counts as 0: a pole's corners computed as
// r sin(pi) cos(phi) differ by 1e-17, far below any float test's resolution. Returns each
// point's representative.
std::vector<uint32_t> MergeCoincident(const std::vector<glm::dvec3>& points)
{
  double magnitude = 0.0;
  for (const glm::dvec3& p : points)
  {
    magnitude = std::max({ magnitude, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z) });
  }
  auto snap = [&](double x) { return std::fabs(x) <= 1e-9 * magnitude ? 0.0 : x; };
  std::vector<uint32_t> order(points.size());
  for (uint32_t i = 0; i < order.size(); ++i)
  {
    order[i] = i;
  }
  auto key = [&](uint32_t i)
  { return std::make_tuple(snap(points[i].x), snap(points[i].y), snap(points[i].z)); };
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
  std::vector<uint32_t> same(points.size());
  for (size_t k = 0; k < order.size(); ++k)
  {
    same[order[k]] = k > 0 && key(order[k]) == key(order[k - 1]) ? same[order[k - 1]] : order[k];
  }
  return same;
}

// Whether the triangles form a closed surface (finite corners, no collapsed edge, each edge on
// exactly two triangles once coincident corners merge); `coherent`: the two triangles of every
// edge run along it in opposite directions. lo, hi: the corners' box.
bool Closed(const std::vector<glm::dvec3>& points, const std::vector<glm::u32vec3>& triangles,
  bool& coherent, glm::dvec3& lo, glm::dvec3& hi, std::vector<uint32_t>& same)
{
  same = MergeCoincident(points);
  lo = glm::dvec3(std::numeric_limits<double>::infinity());
  hi = -lo;
  // Each use of an edge, bucketed by its smaller vertex (a counting sort): its larger vertex
  // and its direction, (b << 1) | (a < b).
  std::vector<uint32_t> start(points.size() + 1, 0);
  for (const glm::u32vec3& t : triangles)
  {
    const uint32_t ids[3] = { t.x, t.y, t.z };
    for (int k = 0; k < 3; ++k)
    {
      if (ids[k] >= points.size() || !Finite(points[ids[k]]))
      {
        return false; // a triangle Embree does not hold: the surface has a hole
      }
      lo = glm::min(lo, points[ids[k]]);
      hi = glm::max(hi, points[ids[k]]);
    }
    for (int k = 0; k < 3; ++k)
    {
      const uint32_t a = same[ids[k]], b = same[ids[(k + 1) % 3]];
      if (a == b)
      {
        return false; // a collapsed edge
      }
      ++start[std::min(a, b) + 1];
    }
  }
  for (size_t v = 0; v < points.size(); ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<uint64_t> uses(start.back());
  std::vector<uint32_t> next(start.begin(), start.end() - 1);
  for (const glm::u32vec3& t : triangles)
  {
    const uint32_t ids[3] = { t.x, t.y, t.z };
    for (int k = 0; k < 3; ++k)
    {
      const uint32_t a = same[ids[k]], b = same[ids[(k + 1) % 3]];
      uses[next[std::min(a, b)]++] = (uint64_t(std::max(a, b)) << 1) | (a < b ? 1u : 0u);
    }
  }
  coherent = true;
  for (size_t v = 0; v < points.size(); ++v)
  {
    const auto first = uses.begin() + start[v], last = uses.begin() + start[v + 1];
    std::sort(first, last); // a vertex's few edges
    for (auto e = first; e != last; e += 2)
    {
      if (e + 1 == last || (e[0] >> 1) != (e[1] >> 1) ||
        (e + 2 != last && (e[2] >> 1) == (e[0] >> 1)))
      {
        return false; // an edge on one triangle, or on more than two: not closed
      }
      coherent = coherent && (e[0] & 1u) != (e[1] & 1u);
    }
  }
  return true;
}

// Star-shaped around c: every triangle's plane leaves c strictly on one side, the same for all
// (by their corner order). +1: their normals face away from c; -1: towards it; 0: neither.
int StarSide(const std::vector<glm::dvec3>& points, const std::vector<glm::u32vec3>& triangles,
  const glm::dvec3& c, double r)
{
  size_t away = 0, towards = 0;
  for (const glm::u32vec3& t : triangles)
  {
    const glm::dvec3 e1 = points[t.y] - points[t.x], e2 = points[t.z] - points[t.x];
    const glm::dvec3 n = glm::cross(e1, e2);
    const double len = glm::length(n);
    const double h = len > 0.0 ? glm::dot(n, points[t.x] - c) / len : 0.0;
    // (A sliver, sin below 1e-5, might change orientation with rounding: not trusted.)
    if (!(std::fabs(h) > 1e-6 * r) || !(len > 1e-5 * glm::length(e1) * glm::length(e2)))
    {
      return 0; // c (nearly) in its plane, or a sliver: not known star-shaped
    }
    ++(h > 0.0 ? away : towards);
  }
  return (away == 0) == (towards == 0) ? 0 : (away > 0 ? 1 : -1);
}
}

bool ShadowCulling::InnerBall(const std::vector<glm::dvec3>& points,
  const std::vector<glm::u32vec3>& triangles, Ball& ball, std::vector<uint32_t>* representatives)
{
  bool coherent = false;
  std::vector<uint32_t> same;
  if (triangles.size() < 4 || !Closed(points, triangles, coherent, ball.Lo, ball.Hi, same))
  {
    return false;
  }
  // The centre: the corners' mean or the box's centre, whichever is deeper inside. Inside means
  // an odd number of crossings along at least two of three rays and no ray with an even number
  // (a ray that meets an edge or grazes a plane is not counted).
  glm::dvec3 mean(0.0);
  for (const glm::u32vec3& t : triangles)
  {
    mean += (points[t.x] + points[t.y] + points[t.z]) / (3.0 * double(triangles.size()));
  }
  const glm::dvec3 directions[3] = { glm::normalize(glm::dvec3(0.5390, 0.7193, 0.4381)),
    glm::normalize(glm::dvec3(-0.3041, 0.2357, 0.9230)),
    glm::normalize(glm::dvec3(0.8106, -0.5112, 0.2857)) };
  ball.R = 0.0;
  for (const glm::dvec3& c : { mean, 0.5 * (ball.Lo + ball.Hi) })
  {
    int odd = 0, even = 0;
    for (const glm::dvec3& d : directions)
    {
      const int parity = CrossingParity(points, triangles, c, d);
      odd += parity == 1 ? 1 : 0;
      even += parity == 0 ? 1 : 0;
    }
    if (even > 0 || odd < 2)
    {
      continue; // outside, or not proved inside
    }
    double r2 = std::numeric_limits<double>::infinity();
    for (const glm::u32vec3& t : triangles)
    {
      const glm::dvec3 n = Nearest(c, points[t.x], points[t.y], points[t.z]) - c;
      r2 = std::min(r2, glm::dot(n, n));
    }
    if (std::sqrt(r2) > ball.R)
    {
      ball.R = std::sqrt(r2);
      ball.C = c;
    }
  }
  if (!(ball.R > 0.0) || !std::isfinite(ball.R))
  {
    return false;
  }
  ball.Outward = coherent ? StarSide(points, triangles, ball.C, ball.R) : 0;
  if (representatives)
  {
    *representatives = std::move(same);
  }
  return true;
}

bool ShadowCulling::AllMeet(
  const glm::dvec3* corners, int n, const Ball& b, const glm::dvec3& light, bool positional) const
{
  const double r = b.R - 4.0 * this->Margin;
  if (!(r > 0.0))
  {
    return false;
  }
  for (int k = 0; k < n; ++k)
  {
    const glm::dvec3& p = corners[k];
    const glm::dvec3 d = positional ? light - p : light;
    const double dd = glm::dot(d, d);
    if (!(dd > 0.0))
    {
      return false;
    }
    double t = glm::dot(b.C - p, d) / dd;
    t = positional ? std::min(1.0, std::max(0.0, t)) : std::max(0.0, t);
    const glm::dvec3 miss = p + t * d - b.C;
    if (!(glm::dot(miss, miss) <= r * r))
    {
      return false;
    }
  }
  return true;
}

uint32_t ShadowCulling::ClassifyBlocked(int32_t t, const glm::dvec3& light, bool positional) const
{
  if (this->Balls.empty() || t < 0 || t >= this->GetNumberOfTriangles() || !Finite(light))
  {
    return 0u;
  }
  const glm::dvec3* tri = &this->Corners[3 * size_t(t)];
  if (!Finite(tri[0]) || !Finite(tri[1]) || !Finite(tri[2]))
  {
    return 0u;
  }
  const bool cells = this->HasCells(tri);
  uint32_t mask = 0u;
  for (const Ball& b : this->Balls)
  {
    if (positional)
    {
      // The light outside the mesh's box (so outside the mesh), far enough that the crossing
      // lies before the rays' end.
      if (!(b.Clearance(light) >
            2.0 * this->Margin + 1e-6 * (glm::length(light - b.C) + this->Extent)))
      {
        continue;
      }
    }
    if (this->AllMeet(tri, 3, b, light, positional))
    {
      return AllCells;
    }
    if (cells)
    {
      ForEachCell(tri,
        [&](int bit, const glm::dvec3 cell[3])
        { mask |= this->AllMeet(cell, 3, b, light, positional) ? 1u << bit : 0u; });
    }
  }
  return mask;
}

} // namespace vtkShadingCore
