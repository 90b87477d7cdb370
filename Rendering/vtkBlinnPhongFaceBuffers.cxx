// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongFaceBuffers.h"

#include "vtkBlinnPhongMapperAccess.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <cstring>

namespace
{
vtkOpenGLPolyDataMapper* StockMapper(vtkAbstractMapper* mapper)
{
  vtkOpenGLPolyDataMapper* pdm = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  // Only the plain mapper draws each IBO from its start (gl_PrimitiveID indexes it directly).
  return pdm && std::strcmp(pdm->GetClassName(), "vtkOpenGLPolyDataMapper") == 0 ? pdm : nullptr;
}

// A VBO the shader reads as a buffer texture: `components` values of `type`, tightly packed.
bool Readable(vtkOpenGLVertexBufferObject* vbo, int type, int components)
{
  const int size = type == VTK_FLOAT ? 4 : 1;
  return vbo && vbo->GetDataType() == type && vbo->GetNumberOfComponents() == components &&
    vbo->GetStride() == static_cast<unsigned int>(size * components) &&
    vbo->GetNumberOfTuples() > 0;
}
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongFaceBuffers::CanRead(vtkAbstractMapper* mapper, bool colours)
{
  vtkOpenGLPolyDataMapper* pdm = StockMapper(mapper);
  return pdm && Readable(vtkBlinnPhongMapperAccess::VBO(pdm, "vertexMC"), VTK_FLOAT, 3) &&
    (!colours ||
      Readable(vtkBlinnPhongMapperAccess::VBO(pdm, "scalarColor"), VTK_UNSIGNED_CHAR, 4));
}

//------------------------------------------------------------------------------
vtkIdType vtkBlinnPhongFaceBuffers::NumberOfTriangles(vtkAbstractMapper* mapper)
{
  vtkOpenGLPolyDataMapper* pdm = StockMapper(mapper);
  return pdm ? vtkBlinnPhongMapperAccess::NumberOfTriangles(pdm) : 0;
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongFaceBuffers::Apply(vtkShaderProgram* program, vtkAbstractMapper* mapper,
  vtkOpenGLVertexArrayObject* vao, vtkRenderer* renderer)
{
  if (!program->IsUniformUsed("bpFaceIndices"))
  {
    return true;
  }
  // The previous program's draws are issued: its units can be reused.
  this->EndFrame();
  vtkOpenGLPolyDataMapper* pdm = StockMapper(mapper);
  vtkOpenGLRenderWindow* win =
    renderer ? vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) : nullptr;
  vtkOpenGLIndexBufferObject* ibo =
    pdm ? vtkBlinnPhongMapperAccess::TriangleIBO(pdm, vao) : nullptr;
  if (!win || !ibo || ibo->IndexCount == 0)
  {
    return false;
  }
  struct Binding
  {
    const char* Uniform;
    vtkOpenGLBufferObject* Buffer;
    unsigned int Values;
    int Components, Type;
  };
  vtkOpenGLVertexBufferObject* positions = vtkBlinnPhongMapperAccess::VBO(pdm, "vertexMC");
  vtkOpenGLVertexBufferObject* colours = vtkBlinnPhongMapperAccess::VBO(pdm, "scalarColor");
  const bool readsColours = program->IsUniformUsed("bpFaceColors");
  if (!Readable(positions, VTK_FLOAT, 3) ||
    (readsColours && !Readable(colours, VTK_UNSIGNED_CHAR, 4)))
  {
    return false;
  }
  const Binding bindings[NumberOfSlots] = {
    { "bpFaceIndices", ibo, static_cast<unsigned int>(ibo->IndexCount), 1, VTK_FLOAT },
    { "bpFacePositions", positions, static_cast<unsigned int>(positions->GetNumberOfTuples()), 3,
      VTK_FLOAT },
    { "bpFaceColors", colours,
      colours ? static_cast<unsigned int>(colours->GetNumberOfTuples()) : 0u, 4,
      VTK_UNSIGNED_CHAR },
  };
  for (int k = 0; k < NumberOfSlots; ++k)
  {
    const Binding& b = bindings[k];
    if (k == Colours && !readsColours)
    {
      continue;
    }
    if (!this->Textures[k])
    {
      this->Textures[k] = vtkSmartPointer<vtkTextureObject>::New();
    }
    vtkTextureObject* t = this->Textures[k];
    t->SetContext(win);
    // Attached again at every draw: the buffer is the one drawn now, whatever it was before.
    if (!t->CreateTextureBuffer(b.Values, b.Components, b.Type, b.Buffer))
    {
      return false;
    }
    t->Activate();
    if (k == Indices)
    {
      // vtkTextureObject has no 32-bit integer buffer format: the bound texture is made one.
      glTexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, static_cast<GLuint>(b.Buffer->GetHandle()));
    }
    this->Active[k] = true;
    program->SetUniformi(b.Uniform, t->GetTextureUnit());
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongFaceBuffers::EndFrame()
{
  for (int k = 0; k < NumberOfSlots; ++k)
  {
    if (this->Active[k])
    {
      this->Textures[k]->Deactivate();
      this->Active[k] = false;
    }
  }
}

//------------------------------------------------------------------------------
void vtkBlinnPhongFaceBuffers::ReleaseGraphicsResources(vtkWindow* w)
{
  this->EndFrame();
  for (auto& t : this->Textures)
  {
    if (t)
    {
      t->ReleaseGraphicsResources(w);
    }
  }
}
