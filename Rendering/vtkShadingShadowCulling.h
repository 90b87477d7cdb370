// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingShadowCulling.h
 * @brief  VTK-free conservative shadow culling: which (triangle, light) pairs no other triangle
 *         of the scene can shadow, so that their shadow rays need not be cast.
 *
 * Every shadow ray from a point of triangle T towards a positional light L runs inside the
 * tetrahedron conv(T, L) (towards a directional light, inside the prism T swept along the light
 * until it leaves the scene), give or take the ray origin's offset off T. If a separating axis
 * (the volume's face normals, the other triangle's normal, the cross products of their edges)
 * shows that no other triangle meets that volume grown by a margin larger than any ray offset
 * and float rounding, no ray from T can be blocked: the light's visibility there is exactly 1,
 * and the ray service does not cast it. "Unknown" always means "cast the rays", so the test may
 * only err towards casting.
 *
 * One exception to the margin: the plane of T itself. Every shadow ray starts strictly on the
 * light's side of that plane (OffsetRayOrigin), so a triangle lying on or behind it (T's
 * neighbours on a convex surface, the rest of a flat ground) cannot block it; "on" allows the
 * rounding of float corners, 2 float epsilons of the coordinates' magnitude, as the ray offsets
 * treat T itself.
 *
 * Coordinates are those Embree holds: re-centred and rounded to float (converted back exactly),
 * so the triangles tested are the triangles traced. Triangles with a non-finite corner are never
 * hit by Embree and block nothing; as T they are never culled. A bounding-volume hierarchy of
 * its own (boxes, median splits) finds the candidates: a node is skipped when one of the
 * volume's planes separates its box.
 *
 * Unit tests: Testing/Cxx/TestShadowCulling.cxx (the culled values equal the traced ones).
 */
#ifndef vtkShadingShadowCulling_h
#define vtkShadingShadowCulling_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace vtkShadingCore
{

class ShadowCulling
{
public:
  /// The scene's triangles, three corners each (re-centred, as Embree holds them in float).
  void Build(const std::vector<glm::dvec3>& corners);
  int32_t GetNumberOfTriangles() const { return static_cast<int32_t>(this->Corners.size() / 3); }

  /**
   * Whether no triangle other than `t` can block a shadow ray from a point of t towards a
   * positional light at `light` (re-centred), or, when !positional, towards direction `light`
   * (unit) over a distance `reach` (enough to leave the scene). False when unsure: a degenerate
   * or non-finite t, a light in (or grazing) t's plane.
   */
  bool Unblocked(int32_t t, const glm::dvec3& light, bool positional, double reach) const;

  ///@{
  /**
   * The same per cell: a triangle is cut into Cells (16) sub-triangles of its barycentric 4 x 4
   * grid, and bit Cell(b) of the mask says that no ray from a point with barycentrics b can be
   * blocked (AllCells: the whole triangle). Cells are classified only for a large triangle
   * (longest edge above 1/64 of the scene's diagonal) that is blocked as a whole.
   */
  static constexpr uint32_t AllCells = 0xFFFFFFFFu;
  uint32_t Classify(int32_t t, const glm::dvec3& light, bool positional, double reach) const;
  /// The cell (0..31, of which 16 are used) of barycentrics b (b[1], b[2] on the edges from
  /// corner 0); values rounded just outside the triangle go to the nearest cell.
  static int Cell(const double b[3])
  {
    const double x = 4.0 * b[1], y = 4.0 * b[2];
    const int i = std::min(3, std::max(0, static_cast<int>(std::floor(x))));
    const int j = std::min(3 - i, std::max(0, static_cast<int>(std::floor(y))));
    const bool upper = i + j <= 2 && (x - i) + (y - j) > 1.0;
    return (upper ? 16 : 0) + 4 * i + j;
  }
  static bool Covers(uint32_t mask, int cell) { return mask == AllCells || ((mask >> cell) & 1u); }
  ///@}

  ///@{
  /**
   * The converse proof, for umbrae: that every shadow ray from a cell is blocked.
   *
   * A closed mesh (each edge, once coincident float corners are merged, shared by exactly two of
   * its triangles) has an inside: a path between two points crosses it an odd number of times
   * exactly when one of them is inside. InnerBall finds a ball inside such a mesh (centred on a
   * point the parity of a ray proves inside, its radius the distance to the nearest triangle).
   * A segment from any point to a light outside the mesh's box that meets the ball therefore
   * crosses the mesh between the ball and the light: an opaque mesh blocks it. The segments from
   * a convex cell to a point (or along a direction) that meet a ball form a convex set, so the
   * cell's corners decide for the whole cell. The ball is shrunk by 4 margins (ray origin
   * offsets, float rays), and the light must clear the box by 2 margins plus 1e-6 of its
   * distance (the rays stop 1e-7 short of a positional light).
   *
   * SetBalls: those of the scene's opaque closed meshes (in the coordinates of Build).
   * ClassifyBlocked: the mask of cells (Classify's) all of whose rays towards the light are
   * blocked; AllCells for the whole triangle. Cells only for large triangles, as Classify.
   */
  struct Ball
  {
    glm::dvec3 C{ 0.0 };
    double R = 0.0;
    glm::dvec3 Lo{ 0.0 }, Hi{ 0.0 }; // the mesh's box
    /// +1 (or -1): the mesh is coherently oriented and star-shaped around C, every triangle's
    /// normal (by its corner order) facing away from C (or towards it); 0: not known to be.
    /// Then every point a ray from outside the box reaches first lies on a triangle facing
    /// the ray's origin: along any ray from C the surface is crossed outwards only, so the
    /// winding number is never negative, and a first crossing from outside (winding 0) enters.
    int Outward = 0;
    /// How far p lies outside the mesh's box (along its farthest axis; <= 0 inside it).
    double Clearance(const glm::dvec3& p) const
    {
      const glm::dvec3 gap = glm::max(this->Lo - p, p - this->Hi);
      return std::max({ gap.x, gap.y, gap.z });
    }
  };
  /// `representatives` (optional): each point's representative among its coincident points.
  static bool InnerBall(const std::vector<glm::dvec3>& points,
    const std::vector<glm::u32vec3>& triangles, Ball& ball,
    std::vector<uint32_t>* representatives = nullptr);
  void SetBalls(std::vector<Ball> balls) { this->Balls = std::move(balls); }
  bool HasBalls() const { return !this->Balls.empty(); }
  uint32_t ClassifyBlocked(int32_t t, const glm::dvec3& light, bool positional) const;
  ///@}

  /// Bytes held (corners and hierarchy).
  size_t GetMemory() const;

private:
  struct Node
  {
    glm::dvec3 Lo, Hi;
    int32_t Start = 0; // leaf: first index in Order; inner: the right child (left is next)
    int32_t Count = 0; // leaf: its triangles (> 0); inner: 0
  };
  struct Volume;
  /// Whether a triangle is large enough for its cells to be classified (longest edge above
  /// 1/64 of the scene's diagonal).
  bool HasCells(const glm::dvec3 tri[3]) const
  {
    const double longest = std::sqrt(std::max({ glm::dot(tri[1] - tri[0], tri[1] - tri[0]),
      glm::dot(tri[2] - tri[1], tri[2] - tri[1]), glm::dot(tri[0] - tri[2], tri[0] - tri[2]) }));
    return longest > this->Extent / 64.0;
  }
  /// f(bit, corners) for each cell of `tri`'s 4 x 4 grid: its bit (Cell's numbering) and its
  /// three corners.
  template <typename F>
  static void ForEachCell(const glm::dvec3 tri[3], F&& f)
  {
    const glm::dvec3 e1 = (tri[1] - tri[0]) / 4.0, e2 = (tri[2] - tri[0]) / 4.0;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; i + j < 4; ++j)
      {
        for (int upper = 0; upper < (i + j <= 2 ? 2 : 1); ++upper)
        {
          const glm::dvec3 o = tri[0] + double(i) * e1 + double(j) * e2;
          const glm::dvec3 cell[3] = { upper ? o + e1 : o, upper ? o + e1 + e2 : o + e1, o + e2 };
          f(16 * upper + 4 * i + j, cell);
        }
      }
    }
  }
  int32_t BuildNode(int32_t begin, int32_t end, int depth);
  bool MakeVolume(const glm::dvec3 tri[3], const glm::dvec3& light, bool positional, double reach,
    Volume& v) const;
  bool Blocks(int32_t q, int32_t t, const Volume& v) const;
  /// Whether a triangle other than t may meet v (true also when unsure).
  bool MayBeBlocked(int32_t t, const Volume& v) const;

  std::vector<glm::dvec3> Corners;
  std::vector<int32_t> Order; // triangles with finite corners, in leaf order
  std::vector<glm::dvec3> Centroids;
  std::vector<Node> Nodes;
  std::vector<Ball> Balls;
  /// Whether every ray from the points of convex hull(corners) towards the light meets `b`.
  bool AllMeet(const glm::dvec3* corners, int n, const Ball& b, const glm::dvec3& light,
    bool positional) const;
  double Margin = 0.0; // larger than any ray origin's offset and the float tests' rounding
  double Extent = 0.0; // the diagonal of the triangles' box
};

} // namespace vtkShadingCore

#endif
