// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongFaceBuffers
 * @brief   The Face frequency without a geometry shader: the drawn triangles' own buffers, read
 *          by the fragment shader through gl_PrimitiveID.
 *
 * At Face, the fragment shader of a stock vtkOpenGLPolyDataMapper finds its triangle's three
 * vertices itself: triangle gl_PrimitiveID of the draw is indices 3t, 3t+1, 3t+2 of the index
 * buffer being drawn (triangles and strips are both triangle lists in VTK's IBOs), and their
 * positions (and point colours) are the mapper's own VBOs. Both are bound as buffer textures
 * (usamplerBuffer bpFaceIndices, samplerBuffer bpFacePositions and bpFaceColors), nothing is
 * copied: the shader then evaluates the model once per triangle's centroid with the face
 * normal, the same arithmetic as the geometry shader it replaces, so every fragment of a
 * triangle gets the same colour.
 *
 * CanRead() says at shader-build time whether a mapper's VBOs have the layout the shader reads
 * (float xyz positions, RGBA8 colours, tightly packed); Apply() binds the buffers of the draw
 * whose uniforms are being set (the draws of one program follow its SetShaderParameters);
 * EndFrame() gives the texture units back. Private to vtkBlinnPhongPass (not installed).
 */
#ifndef vtkBlinnPhongFaceBuffers_h
#define vtkBlinnPhongFaceBuffers_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

class vtkAbstractMapper;
class vtkOpenGLPolyDataMapper;
class vtkOpenGLVertexArrayObject;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class vtkBlinnPhongFaceBuffers
{
public:
  /// Whether the Face fragment shader can read `mapper`'s positions (and with `colours` its
  /// point colours): a stock vtkOpenGLPolyDataMapper whose VBOs have the layout it reads.
  static bool CanRead(vtkAbstractMapper* mapper, bool colours);
  /// The triangles `mapper` draws (triangles and strips; 0 for other mappers).
  static vtkIdType NumberOfTriangles(vtkAbstractMapper* mapper);

  /// Binds the index buffer drawn with `vao` and the mapper's VBOs for a program that reads
  /// them (bpFaceIndices); false if it reads them and they cannot be bound.
  bool Apply(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkOpenGLVertexArrayObject* vao,
    vtkRenderer* renderer);
  void EndFrame();
  void ReleaseGraphicsResources(vtkWindow* w);

private:
  enum Slot
  {
    Indices,
    Positions,
    Colours,
    NumberOfSlots
  };
  vtkSmartPointer<vtkTextureObject> Textures[NumberOfSlots];
  bool Active[NumberOfSlots] = {};
};

#endif
