// SPDX-License-Identifier: BSD-3-Clause
// vtkShadingHiddenFaces.h: from random eyes outside a closed star-shaped mesh, every skipped
// triangle faces away from the eye by more than the margin (the exact test in double), and so
// does every triangle around its corners; the drawn ones keep their order (or, keeping places,
// the skipped ones become degenerate where they were); about half are
// skipped; eyes inside the box, open, turned or non-star meshes skip nothing; huge coordinates
// change no decision.
#include "vtkShadingCoreTestMeshes.h"
#include "vtkShadingHiddenFaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <random>
#include <vector>

using namespace vtkShadingCore;
using glm::dvec3;
using vtkShadingCoreTest::Sphere;

namespace
{
std::vector<uint32_t> Flat(const ReferenceMesh& m)
{
  std::vector<uint32_t> indices;
  for (const glm::u32vec3& t : m.Triangles)
  {
    indices.insert(indices.end(), { t.x, t.y, t.z });
  }
  return indices;
}

// Checks one selection against the exact definitions; returns the triangles skipped.
size_t Check(const ReferenceMesh& m, HiddenFaces& faces, const dvec3& eye)
{
  const std::vector<uint32_t> indices = Flat(m);
  std::vector<uint32_t> visible;
  const int side = faces.Side(eye);
  EXPECT_NE(side, 0);
  const size_t skipped = faces.Select(eye, side, indices, visible);
  EXPECT_EQ(visible.size() + 3 * skipped, indices.size());
  // Keeping the triangles' places: the same ones skipped, each made degenerate where it was.
  std::vector<uint32_t> inPlace, kept;
  EXPECT_EQ(faces.Select(eye, side, indices, inPlace, true), skipped);
  EXPECT_EQ(inPlace.size(), indices.size());
  size_t degenerate = 0;
  for (size_t k = 0; k + 2 < inPlace.size(); k += 3)
  {
    if (inPlace[k] == inPlace[k + 1] && inPlace[k] == inPlace[k + 2])
    {
      ++degenerate;
      EXPECT_EQ(inPlace[k], indices[k]);
      continue;
    }
    EXPECT_TRUE(std::equal(&inPlace[k], &inPlace[k] + 3, &indices[k]));
    kept.insert(kept.end(), { inPlace[k], inPlace[k + 1], inPlace[k + 2] });
  }
  EXPECT_EQ(degenerate, skipped);
  EXPECT_EQ(kept, visible);
  // The drawn ones in their order, as a subsequence of the triangles.
  std::vector<bool> drawn(m.Triangles.size(), false);
  size_t next = 0;
  for (size_t t = 0; t < m.Triangles.size() && next < visible.size(); ++t)
  {
    const glm::u32vec3& q = m.Triangles[t];
    if (visible[next] == q.x && visible[next + 1] == q.y && visible[next + 2] == q.z)
    {
      drawn[t] = true;
      next += 3;
    }
  }
  EXPECT_EQ(next, visible.size());
  // Each corner's triangles (by its coordinates).
  std::map<std::array<double, 3>, std::vector<size_t>> around;
  for (size_t t = 0; t < m.Triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const dvec3& p = m.Points[m.Triangles[t][k]];
      around[{ p.x, p.y, p.z }].push_back(t);
    }
  }
  auto away = [&](size_t t)
  {
    const glm::u32vec3& q = m.Triangles[t];
    const dvec3 a = m.Points[q.x], b = m.Points[q.y], c = m.Points[q.z];
    const dvec3 n = glm::cross(b - a, c - a);
    for (const dvec3& p : { a, b, c, (a + b + c) / 3.0 })
    {
      if (!HiddenFaces::FacesAway(n, p, eye, side))
      {
        return false;
      }
    }
    return true;
  };
  for (size_t t = 0; t < m.Triangles.size(); ++t)
  {
    if (drawn[t])
    {
      continue;
    }
    // Skipped: it faces away, and so does every triangle around each of its corners.
    EXPECT_TRUE(away(t)) << "triangle " << t;
    for (int k = 0; k < 3; ++k)
    {
      const dvec3& p = m.Points[m.Triangles[t][k]];
      for (size_t o : around[{ p.x, p.y, p.z }])
      {
        EXPECT_TRUE(away(o)) << "triangle " << t << " skipped beside " << o;
      }
    }
  }
  return skipped;
}
}

TEST(HiddenFaces, SkipsOnlyTrianglesFacingAwayOffTheSilhouette)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), far(1.5, 12.0);
  for (const dvec3& offset : { dvec3(0.0), dvec3(3e6, -2e6, 1e6) })
  {
    const ReferenceMesh sphere = Sphere(offset + dvec3(0.0, 0.0, 1.5), 0.6, 64, 32);
    HiddenFaces faces;
    ASSERT_TRUE(faces.Build(sphere.Points, sphere.Triangles));
    size_t least = sphere.Triangles.size(), most = 0;
    for (int v = 0; v < 40; ++v)
    {
      const dvec3 d = glm::normalize(dvec3(u(rng), u(rng), u(rng)) + dvec3(1e-3));
      const dvec3 eye = offset + dvec3(0.0, 0.0, 1.5) + far(rng) * 0.6 * d;
      const size_t skipped = Check(sphere, faces, eye);
      least = std::min(least, skipped);
      most = std::max(most, skipped);
    }
    std::printf("offset %g: %zu to %zu of %zu triangles skipped\n", offset.x, least, most,
      sphere.Triangles.size());
    EXPECT_GT(least, sphere.Triangles.size() / 4);
    EXPECT_LT(most, sphere.Triangles.size());
  }
  // An inverted sphere hides its other side.
  ReferenceMesh inverted = Sphere(dvec3(0.0), 1.0, 32, 16);
  for (glm::u32vec3& t : inverted.Triangles)
  {
    std::swap(t.y, t.z);
  }
  HiddenFaces faces;
  ASSERT_TRUE(faces.Build(inverted.Points, inverted.Triangles));
  EXPECT_EQ(faces.Side(dvec3(0.0, 0.0, 5.0)), -1);
  EXPECT_GT(Check(inverted, faces, dvec3(0.0, 0.0, 5.0)), inverted.Triangles.size() / 4);
}

TEST(HiddenFaces, SkipsNothingItCannotProve)
{
  const ReferenceMesh sphere = Sphere(dvec3(0.0), 1.0, 32, 16);
  HiddenFaces faces;
  ASSERT_TRUE(faces.Build(sphere.Points, sphere.Triangles));
  const std::vector<uint32_t> indices = Flat(sphere);
  std::vector<uint32_t> visible;
  // Eyes inside the box (inside the sphere, or in a corner of the box outside it).
  for (const dvec3& eye : { dvec3(0.0), dvec3(0.95, 0.95, 0.95), dvec3(0.0, 0.0, 1.0) })
  {
    EXPECT_EQ(faces.Side(eye), 0);
    EXPECT_EQ(faces.Select(eye, 0, indices, visible), 0u);
    EXPECT_EQ(visible, indices);
  }
  EXPECT_EQ(faces.Side(dvec3(std::nan(""), 0.0, 5.0)), 0);
  // Indices that are not the built triangles': all drawn.
  std::vector<uint32_t> fewer(indices.begin(), indices.end() - 3);
  EXPECT_EQ(faces.Select(dvec3(0.0, 0.0, 5.0), 1, fewer, visible), 0u);
  EXPECT_EQ(visible, fewer);
  // Open, one triangle turned, not star-shaped (a torus), empty: not usable.
  ReferenceMesh open = sphere;
  open.Triangles.pop_back();
  ReferenceMesh turned = sphere;
  std::swap(turned.Triangles[10].y, turned.Triangles[10].z);
  const ReferenceMesh torus = vtkShadingCoreTest::Torus(dvec3(0.0), 1.0, 0.3, 24, 12);
  for (const ReferenceMesh* m : std::vector<const ReferenceMesh*>{ &open, &turned, &torus })
  {
    HiddenFaces f;
    EXPECT_FALSE(f.Build(m->Points, m->Triangles));
    EXPECT_FALSE(f.Usable());
    EXPECT_EQ(f.Side(dvec3(0.0, 0.0, 5.0)), 0);
  }
  HiddenFaces empty;
  EXPECT_FALSE(empty.Build({}, {}));
}
