// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongHiddenFaces
 * @brief   The pass's raster draws skip the back faces of closed meshes that the depth test
 *          would hide anyway (vtkShadingHiddenFaces.h says which and why), so that llvmpipe and
 *          other software rasterizers shade and set up about half the triangles.
 *
 * Apply() runs in SetShaderParameters, just before a stock vtkOpenGLPolyDataMapper draws its
 * triangle index buffer: for a draw that qualifies it writes the triangles the eye may see to
 * the front of that buffer and sets the mapper's index count to theirs; EndFrame() writes the
 * mapper's own indices back and restores the count, so that outside the pass's frame (picking,
 * another renderer, a pass removed) the mapper's buffers are its own again. The first indices
 * are read back from the buffer itself, the triangles the mapper draws.
 *
 * A draw qualifies when: the mapper is a plain vtkOpenGLPolyDataMapper drawing its triangles
 * (not strips, vertices or a selection), without clipping planes, and no hardware selector is
 * rendering (it reads cell ids by primitive id); the actor is opaque, drawn as a surface,
 * without front-face culling; the camera is a perspective one (not off-axis, not stereo) whose
 * eye is outside the mesh's box; and the mesh is closed, coherently oriented and star-shaped
 * (HiddenFaces::Build). A draw that reads per-triangle data by gl_PrimitiveID (Face with rays
 * reads its visibility so, VTK its cell colours and normals) keeps every triangle's place: the
 * skipped ones are written as degenerate triangles (no fragment), not removed. The analysis runs
 * once per mapper build, at the second frame that draws the same build: a mesh that changes every
 * frame is never analysed. Selection is redone only when the eye (in the mesh's coordinates) moves.
 *
 * Private to vtkBlinnPhongPass (not installed).
 */
#ifndef vtkBlinnPhongHiddenFaces_h
#define vtkBlinnPhongHiddenFaces_h

#include "vtkType.h"

#include <map>
#include <memory>

class vtkAbstractMapper;
class vtkOpenGLVertexArrayObject;
class vtkProp;
class vtkRenderer;
class vtkShaderProgram;

class vtkBlinnPhongHiddenFaces
{
public:
  vtkBlinnPhongHiddenFaces();
  ~vtkBlinnPhongHiddenFaces();
  vtkBlinnPhongHiddenFaces(const vtkBlinnPhongHiddenFaces&) = delete;
  vtkBlinnPhongHiddenFaces& operator=(const vtkBlinnPhongHiddenFaces&) = delete;

  /// Before the draw of `vao` by `mapper`: skips its hidden back faces when the draw qualifies
  /// (else makes sure the mapper draws its own indices).
  void Apply(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* vao, vtkRenderer* renderer, bool enabled);
  /// After the frame: every mapper's own indices back.
  void EndFrame();
  /// Forgets every mapper (their indices restored first, when the context is current).
  void Clear();

  vtkIdType GetSkippedLastFrame() const { return this->SkippedLastFrame; }
  vtkIdType GetNumberOfAnalyses() const { return this->Analyses; }
  size_t GetMemory() const;

private:
  struct Entry;
  void Restore(Entry& e);
  std::map<const void*, std::unique_ptr<Entry>> Entries;
  vtkIdType Skipped = 0, SkippedLastFrame = 0, Analyses = 0;
  unsigned long Frame = 0;
};

#endif
