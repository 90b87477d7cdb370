// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingShadowCulling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtkShadingCore
{

namespace
{
constexpr double FloatEps = std::numeric_limits<float>::epsilon();
constexpr int32_t LeafSize = 4;

double MaxAbs(const glm::dvec3& p)
{
  return std::max({ std::fabs(p.x), std::fabs(p.y), std::fabs(p.z) });
}

bool Finite(const glm::dvec3& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// The smallest and largest of dot(n, x) over the box [lo, hi].
void BoxRange(
  const glm::dvec3& n, const glm::dvec3& lo, const glm::dvec3& hi, double& mn, double& mx)
{
  mn = mx = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double a = n[k] * lo[k], b = n[k] * hi[k];
    mn += std::min(a, b);
    mx += std::max(a, b);
  }
}
}

// The volume every shadow ray of (T, light) runs in: its corners, edges and face planes (unit
// outward normals), and T's own plane (unit normal towards the light).
struct ShadowCulling::Volume
{
  glm::dvec3 V[6];
  int NV = 0;
  glm::dvec3 Edge[6];
  int NE = 0;
  glm::dvec3 FaceN[4];
  double FaceD[4];
  int NF = 0;
  glm::dvec3 N;
  double D = 0.0;
  double Coplanar = 0.0; // 2 eps |T|inf: how far "on" T's plane may be above it
  glm::dvec3 Lo, Hi;     // the corners' box grown by the margin

  // A face through p and q and (for a tetrahedron) the apex or (for a prism) along `along`,
  // facing away from r. False when it is degenerate.
  bool AddFace(
    const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& along, const glm::dvec3& r)
  {
    glm::dvec3 m = glm::cross(q - p, along);
    const double len = glm::length(m);
    if (!(len > 0.0) || !std::isfinite(len))
    {
      return false;
    }
    m /= len;
    if (glm::dot(m, r - p) > 0.0)
    {
      m = -m;
    }
    this->FaceN[this->NF] = m;
    this->FaceD[this->NF] = glm::dot(m, p);
    ++this->NF;
    return true;
  }
};

void ShadowCulling::Build(const std::vector<glm::dvec3>& corners)
{
  // Every coordinate as Embree holds it: rounded to float.
  this->Corners.resize(corners.size());
  std::transform(corners.begin(), corners.end(), this->Corners.begin(),
    [](const glm::dvec3& p) { return glm::dvec3(glm::vec3(p)); });
  const int32_t n = this->GetNumberOfTriangles();
  this->Order.clear();
  this->Centroids.assign(static_cast<size_t>(n), glm::dvec3(0.0));
  double magnitude = 0.0;
  for (int32_t t = 0; t < n; ++t)
  {
    const glm::dvec3* c = &this->Corners[3 * size_t(t)];
    if (Finite(c[0]) && Finite(c[1]) && Finite(c[2]))
    {
      this->Order.push_back(t);
      this->Centroids[t] = (c[0] + c[1] + c[2]) / 3.0;
      magnitude = std::max({ magnitude, MaxAbs(c[0]), MaxAbs(c[1]), MaxAbs(c[2]) });
    }
  }
  // Ray origins move at most ~13 eps |p| off the surface (OffsetRayOrigin of an error bound of
  // at most 6 eps |p|, plus rounding), and float ray directions and Embree's float triangle
  // test add a few eps more over the scene: 64 eps of the scene's magnitude covers them all.
  this->Margin = 64.0 * FloatEps * magnitude;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (int32_t t : this->Order)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo = glm::min(lo, this->Corners[3 * size_t(t) + k]);
      hi = glm::max(hi, this->Corners[3 * size_t(t) + k]);
    }
  }
  this->Extent = this->Order.empty() ? 0.0 : glm::length(hi - lo);
  this->Nodes.clear();
  if (!this->Order.empty())
  {
    this->Nodes.reserve(2 * this->Order.size() / LeafSize + 1);
    this->BuildNode(0, static_cast<int32_t>(this->Order.size()), 0);
  }
  std::vector<glm::dvec3>().swap(this->Centroids); // only the build needs them
}

int32_t ShadowCulling::BuildNode(int32_t begin, int32_t end, int depth)
{
  const int32_t index = static_cast<int32_t>(this->Nodes.size());
  this->Nodes.emplace_back();
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo), clo(lo), chi(-lo);
  for (int32_t i = begin; i < end; ++i)
  {
    const int32_t t = this->Order[i];
    for (int k = 0; k < 3; ++k)
    {
      lo = glm::min(lo, this->Corners[3 * size_t(t) + k]);
      hi = glm::max(hi, this->Corners[3 * size_t(t) + k]);
    }
    clo = glm::min(clo, this->Centroids[t]);
    chi = glm::max(chi, this->Centroids[t]);
  }
  this->Nodes[index].Lo = lo;
  this->Nodes[index].Hi = hi;
  const glm::dvec3 extent = chi - clo;
  if (end - begin <= LeafSize || depth >= 60 || !(std::max({ extent.x, extent.y, extent.z }) > 0.0))
  {
    this->Nodes[index].Start = begin;
    this->Nodes[index].Count = end - begin;
    return index;
  }
  const int axis =
    extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const int32_t mid = begin + (end - begin) / 2;
  std::nth_element(this->Order.begin() + begin, this->Order.begin() + mid,
    this->Order.begin() + end,
    [&](int32_t a, int32_t b) { return this->Centroids[a][axis] < this->Centroids[b][axis]; });
  this->BuildNode(begin, mid, depth + 1);
  const int32_t right = this->BuildNode(mid, end, depth + 1);
  this->Nodes[index].Start = right;
  return index;
}

// Whether triangle q may meet the volume: no separating axis was found.
bool ShadowCulling::Blocks(int32_t q, int32_t t, const Volume& v) const
{
  if (q == t)
  {
    return false;
  }
  const glm::dvec3* c = &this->Corners[3 * size_t(q)];
  // On or behind T's plane: no ray can reach it.
  const double coplanar =
    std::max(v.Coplanar, 2.0 * FloatEps * std::max({ MaxAbs(c[0]), MaxAbs(c[1]), MaxAbs(c[2]) }));
  if (std::max({ glm::dot(v.N, c[0]), glm::dot(v.N, c[1]), glm::dot(v.N, c[2]) }) - v.D <= coplanar)
  {
    return false;
  }
  auto separates = [&](const glm::dvec3& u)
  {
    const double len = glm::length(u);
    if (!(len > 0.0) || !std::isfinite(len))
    {
      return false;
    }
    double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
    for (int i = 0; i < v.NV; ++i)
    {
      const double d = glm::dot(u, v.V[i]);
      vmin = std::min(vmin, d);
      vmax = std::max(vmax, d);
    }
    const double d0 = glm::dot(u, c[0]), d1 = glm::dot(u, c[1]), d2 = glm::dot(u, c[2]);
    const double m = this->Margin * len;
    return std::max({ d0, d1, d2 }) < vmin - m || std::min({ d0, d1, d2 }) > vmax + m;
  };
  for (int f = 0; f < v.NF; ++f)
  {
    if (std::min(
          { glm::dot(v.FaceN[f], c[0]), glm::dot(v.FaceN[f], c[1]), glm::dot(v.FaceN[f], c[2]) }) -
        v.FaceD[f] >
      this->Margin)
    {
      return false;
    }
  }
  const glm::dvec3 e[3] = { c[1] - c[0], c[2] - c[1], c[0] - c[2] };
  if (separates(v.N) || separates(glm::cross(e[0], -e[2])))
  {
    return false;
  }
  for (int i = 0; i < v.NE; ++i)
  {
    for (const glm::dvec3& ek : e)
    {
      if (separates(glm::cross(v.Edge[i], ek)))
      {
        return false;
      }
    }
  }
  return true;
}

bool ShadowCulling::MakeVolume(
  const glm::dvec3 tri[3], const glm::dvec3& light, bool positional, double reach, Volume& v) const
{
  const glm::dvec3 &a = tri[0], &b = tri[1], &c = tri[2];
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double len = glm::length(n);
  // A degenerate or needle triangle has no trustworthy plane.
  if (!(len > 1e-9 * (glm::dot(b - a, b - a) + glm::dot(c - a, c - a))) || !std::isfinite(len))
  {
    return false;
  }
  v.N = n / len;
  const double h = positional ? glm::dot(v.N, light - a) : glm::dot(v.N, light);
  // A light in (or grazing) the plane: rays skim the surface; trace them.
  if (positional ? !(std::fabs(h) > 4.0 * this->Margin) : !(std::fabs(h) > 1e-6))
  {
    return false;
  }
  if (h < 0.0)
  {
    v.N = -v.N;
  }
  v.D = glm::dot(v.N, a);
  v.Coplanar = 2.0 * FloatEps * std::max({ MaxAbs(a), MaxAbs(b), MaxAbs(c) });
  v.NV = v.NE = v.NF = 0;
  for (int k = 0; k < 3; ++k)
  {
    v.V[v.NV++] = tri[k];
    v.Edge[v.NE++] = tri[(k + 1) % 3] - tri[k];
  }
  for (int k = 0; k < 3; ++k)
  {
    const glm::dvec3 &p = tri[k], &q = tri[(k + 1) % 3], &r = tri[(k + 2) % 3];
    if (!v.AddFace(p, q, positional ? light - p : light, r))
    {
      return false;
    }
    if (positional)
    {
      v.Edge[v.NE++] = light - p;
    }
    else
    {
      v.V[v.NV++] = p + reach * light;
    }
  }
  if (positional)
  {
    v.V[v.NV++] = light;
  }
  else
  {
    v.Edge[v.NE++] = light;
    v.FaceN[v.NF] = v.N; // the far end of the prism
    v.FaceD[v.NF++] = glm::dot(v.N, v.V[3]);
  }
  v.Lo = v.Hi = v.V[0];
  for (int i = 1; i < v.NV; ++i)
  {
    v.Lo = glm::min(v.Lo, v.V[i]);
    v.Hi = glm::max(v.Hi, v.V[i]);
  }
  v.Lo -= glm::dvec3(this->Margin);
  v.Hi += glm::dvec3(this->Margin);
  return true;
}

bool ShadowCulling::MayBeBlocked(int32_t t, const Volume& v) const
{
  // Depth-first over the nodes whose box no plane of the volume separates.
  int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const int32_t index = stack[--top];
    const Node& node = this->Nodes[index];
    if (glm::any(glm::greaterThan(node.Lo, v.Hi)) || glm::any(glm::lessThan(node.Hi, v.Lo)))
    {
      continue;
    }
    double mn, mx;
    BoxRange(v.N, node.Lo, node.Hi, mn, mx);
    if (mx - v.D <= v.Coplanar)
    {
      continue; // on or behind the base plane
    }
    bool outside = false;
    for (int f = 0; f < v.NF && !outside; ++f)
    {
      BoxRange(v.FaceN[f], node.Lo, node.Hi, mn, mx);
      outside = mn - v.FaceD[f] > this->Margin;
    }
    if (outside)
    {
      continue;
    }
    if (node.Count > 0)
    {
      for (int32_t i = node.Start; i < node.Start + node.Count; ++i)
      {
        if (this->Blocks(this->Order[i], t, v))
        {
          return true;
        }
      }
      continue;
    }
    if (top + 2 > 128)
    {
      return true; // deeper than the hierarchy can be: unsure
    }
    stack[top++] = node.Start;
    stack[top++] = index + 1;
  }
  return false;
}

bool ShadowCulling::Unblocked(
  int32_t t, const glm::dvec3& light, bool positional, double reach) const
{
  return this->Classify(t, light, positional, reach) == AllCells;
}

uint32_t ShadowCulling::Classify(
  int32_t t, const glm::dvec3& light, bool positional, double reach) const
{
  if (t < 0 || t >= this->GetNumberOfTriangles() || this->Nodes.empty() || !Finite(light))
  {
    return 0u;
  }
  const glm::dvec3* tri = &this->Corners[3 * size_t(t)];
  Volume v;
  if (!Finite(tri[0]) || !Finite(tri[1]) || !Finite(tri[2]) ||
    !this->MakeVolume(tri, light, positional, reach, v))
  {
    return 0u;
  }
  if (!this->MayBeBlocked(t, v))
  {
    return AllCells;
  }
  if (!this->HasCells(tri))
  {
    return 0u;
  }
  // Each cell of the 4 x 4 grid (its volume lies inside the triangle's).
  uint32_t mask = 0u;
  ForEachCell(tri,
    [&](int bit, const glm::dvec3 cell[3])
    {
      Volume cv;
      const bool clear =
        this->MakeVolume(cell, light, positional, reach, cv) && !this->MayBeBlocked(t, cv);
      mask |= clear ? 1u << bit : 0u;
    });
  return mask;
}

size_t ShadowCulling::GetMemory() const
{
  return this->Corners.capacity() * sizeof(glm::dvec3) +
    this->Centroids.capacity() * sizeof(glm::dvec3) + this->Order.capacity() * sizeof(int32_t) +
    this->Nodes.capacity() * sizeof(Node) + this->Balls.capacity() * sizeof(Ball);
}

} // namespace vtkShadingCore
