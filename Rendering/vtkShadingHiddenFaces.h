// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingHiddenFaces.h
 * @brief  VTK-free: which triangles of a closed mesh an eye outside it cannot see, so that a
 *         draw with a depth test may skip them without changing a pixel.
 *
 * A closed, coherently oriented mesh that is star-shaped around a point inside it, every
 * triangle facing away from that point (ShadowCulling::Ball::Outward), is crossed outwards
 * only along any ray from that point. So from an eye outside the mesh's box, the first point
 * of the mesh a view ray meets lies on a triangle that faces the eye, and every triangle that
 * faces away from the eye lies behind another one along each of its view rays: the depth test
 * rejects its fragments. (A mesh oriented inwards, Outward = -1, hides its front faces.)
 *
 * Skipped are only the triangles that face away by more than `Margin` of their distance (those
 * seen nearly edge-on have an ill-conditioned rasterised depth) and all of whose neighbours
 * (the triangles around its corners) do too: at the silhouette a back face meets a front one,
 * their depths at a pixel there are nearly equal, and rounding may let either win (as it does
 * without the skip: the image keeps that pixel). Coincident corners count as one. The pass's tests
 * compare images with and without the skip, pixel for pixel.
 *
 * Build() analyses a mesh once (ShadowCulling::InnerBall); Side() says whether an eye (in the
 * mesh's coordinates) is outside its box by more than rounding; Select() writes the indices of
 * the triangles that may be seen, in their order. Select's test is the exact one made
 * conservative: float planes relative to the mesh's centre, and the distance bounded by the
 * eye's distance to the centre plus the mesh's radius, with a rounding allowance far below the
 * margin.
 *
 * Unit tests: Testing/Cxx/TestShadowCulling.cxx (HiddenFaces); Testing/Rendering (the images).
 */
#ifndef vtkShadingHiddenFaces_h
#define vtkShadingHiddenFaces_h

#include "vtkShadingShadowCulling.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace vtkShadingCore
{

class HiddenFaces
{
public:
  /// A triangle is hidden when it faces away from the eye by more than Margin of the distance.
  static constexpr double Margin = 1e-3;

  /// The exact test: a triangle with normal n (any length) through p, on a mesh whose hiding
  /// side is `side` (+1 or -1; 0 hides nothing).
  static bool FacesAway(const glm::dvec3& n, const glm::dvec3& p, const glm::dvec3& eye, int side)
  {
    const glm::dvec3 d = eye - p;
    return side != 0 && side * glm::dot(n, d) < -Margin * glm::length(n) * glm::length(d);
  }

  /// The side whose back faces hide (Ball::Outward) when `eye` is outside the box of `ball`
  /// (a mesh InnerBall accepted) by more than rounding; else 0.
  static int Side(const ShadowCulling::Ball& ball, const glm::dvec3& eye)
  {
    const double clear = ball.Clearance(eye);
    return clear > 1e-6 * glm::length(ball.Hi - ball.Lo) && std::isfinite(clear) ? ball.Outward : 0;
  }

  /// Analyses a mesh; true when its back faces hide (then Select can skip triangles).
  bool Build(const std::vector<glm::dvec3>& points, const std::vector<glm::u32vec3>& triangles);
  bool Usable() const { return this->Ball.Outward != 0; }
  int Side(const glm::dvec3& eye) const { return this->Usable() ? Side(this->Ball, eye) : 0; }

  /// The triangles (three indices each, as Build's) that `eye` may see, in order, into
  /// `visible`; returns how many were skipped. Needs side = Side(eye) != 0. With `keepIds`
  /// every triangle keeps its place and a skipped one becomes degenerate (its first corner
  /// three times: no fragment), for draws that number their triangles (gl_PrimitiveID).
  size_t Select(const glm::dvec3& eye, int side, const std::vector<uint32_t>& indices,
    std::vector<uint32_t>& visible, bool keepIds = false);

  size_t GetNumberOfTriangles() const { return this->Planes.size(); }
  size_t GetMemory() const
  {
    return this->Planes.capacity() * sizeof(glm::vec4) + this->Same.capacity() * 4 +
      this->Away.capacity() + this->NearFront.capacity();
  }

private:
  ShadowCulling::Ball Ball;
  glm::dvec3 Centre{ 0.0 };
  double Radius = 0.0;                  // the farthest corner from Centre
  std::vector<glm::vec4> Planes;        // unit normal and its offset n.(p - Centre), per triangle
  std::vector<uint32_t> Same;           // each point's representative among its coincident points
  std::vector<uint8_t> Away, NearFront; // Select's scratch: per triangle, per representative
};

} // namespace vtkShadingCore

#endif
