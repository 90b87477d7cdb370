// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongPixelTriangles
 * @brief   Fragment shading points from the rasterizer: which triangle of the ray-traced scene
 *          covers each pixel centre of the viewport, drawn on the GPU and read back.
 *
 * The visibility stage's alternative to one CPU primary ray per pixel (issue 12): the traced
 * meshes are drawn, depth-tested, into an offscreen RGBA8 target of the viewport's size with the
 * camera's composite projection (the one whose inverse the primary rays use), each fragment
 * writing its triangle's index in the ray service's concatenated list plus one; the target is
 * read back. The stage then rebuilds each pixel's point exactly on that triangle in double
 * (RayService::HitOnTriangle), so no depth or position from the GPU enters the shading point:
 * its error bound (and so the ray offsets) is the one of a traced hit.
 *
 * The vertices (re-centred on the ray service's centre, as float, three per triangle, each with
 * its triangle's id as a flat RGBA8 attribute: llvmpipe's gl_PrimitiveID path is slower) are
 * uploaded once per ray-traced scene; a frame draws each requested mesh with one glDrawArrays,
 * or, where back faces hide (a closed, star-shaped mesh seen from outside its box by a
 * perspective camera: RayService::BackFaceSide), all of them with one glDrawElements over the
 * triangles that may be seen (llvmpipe pays for every small triangle it sets up).
 * GL state is kept as it was (vtkOpenGLState's scoped values, the framebuffer bindings pushed
 * and popped). Private to the pass (not installed).
 */
#ifndef vtkBlinnPhongPixelTriangles_h
#define vtkBlinnPhongPixelTriangles_h

#include "vtkSmartPointer.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace vtkShadingCore
{
class RayService;
}
class vtkOpenGLBufferObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkWindow;

class vtkBlinnPhongPixelTriangles
{
public:
  vtkBlinnPhongPixelTriangles();
  ~vtkBlinnPhongPixelTriangles();
  vtkBlinnPhongPixelTriangles(const vtkBlinnPhongPixelTriangles&) = delete;
  vtkBlinnPhongPixelTriangles& operator=(const vtkBlinnPhongPixelTriangles&) = delete;

  /**
   * Draws `meshes` (indices into `rays`' scene) with `worldToClip` (VTK's row-major
   * world-to-clip matrix, column vectors) into a `w` x `h` target and sets ids[j * w + i] to the
   * concatenated index + 1 of the triangle nearest the eye at pixel (i, j), 0 where none is.
   * `scene` identifies the ray service's scene (a new value uploads its vertices again). Returns
   * false when the GPU cannot do it (no framebuffer, no program): the caller traces rays then.
   */
  bool Render(vtkOpenGLRenderWindow* win, const vtkShadingCore::RayService& rays,
    unsigned long long scene, const std::vector<int32_t>& meshes, const double worldToClip[16],
    int w, int h, std::vector<uint32_t>& ids, const glm::dvec3* eye = nullptr);

  /// Triangles the last Render did not draw: back faces no ray from `eye` (a perspective
  /// camera's position) can reach first (RayService::HiddenFromEye).
  long long GetNumberOfHiddenTriangles() const { return this->Hidden; }

  void ReleaseGraphicsResources(vtkWindow* w);

private:
  bool Upload(const vtkShadingCore::RayService& rays);
  bool CullAndDraw(const vtkShadingCore::RayService& rays, const std::vector<int32_t>& meshes,
    const glm::dvec3* eye);

  vtkSmartPointer<vtkOpenGLFramebufferObject> Target;
  vtkSmartPointer<vtkOpenGLBufferObject> Vertices;
  vtkSmartPointer<vtkOpenGLBufferObject> Indices; // the drawn triangles' vertices, when culled
  std::vector<uint32_t> Drawn;
  long long Hidden = 0;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> Array;
  vtkOpenGLRenderWindow* Context = nullptr;
  unsigned long long Scene = 0; // the scene whose vertices are uploaded (0: none)
  int Size[2] = { 0, 0 };
};

#endif
