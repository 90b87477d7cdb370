// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongMapperAccess
 * @brief   Read access to the state a vtkOpenGLPolyDataMapper has decided before it builds a
 *          shader (which primitive, whether it is lit, which attributes the VBO holds).
 *
 * Pointers to protected members named through a derived class are valid for any
 * vtkOpenGLPolyDataMapper; nothing is written. Private to vtkBlinnPhongPass (not installed).
 */
#ifndef vtkBlinnPhongMapperAccess_h
#define vtkBlinnPhongMapperAccess_h

#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"

class vtkBlinnPhongMapperAccess : public vtkOpenGLPolyDataMapper
{
public:
  static vtkOpenGLHelper* LastBO(vtkOpenGLPolyDataMapper* m)
  {
    return m->*(&vtkBlinnPhongMapperAccess::LastBoundBO);
  }
  static bool Lit(vtkOpenGLPolyDataMapper* m, vtkOpenGLHelper* bo)
  {
    auto& infos = m->*(&vtkBlinnPhongMapperAccess::PrimitiveInfo);
    auto it = infos.find(bo);
    return it != infos.end() && it->second.LastLightComplexity > 0 && it->second.LastLightCount > 0;
  }
  static int Components(vtkOpenGLPolyDataMapper* m, const char* attribute)
  {
    vtkOpenGLVertexBufferObjectGroup* vbos = m->*(&vtkBlinnPhongMapperAccess::VBOs);
    return vbos ? vbos->GetNumberOfComponents(attribute) : 0;
  }
  static bool IsStrips(vtkOpenGLPolyDataMapper* m, vtkOpenGLVertexArrayObject* vao)
  {
    return vao && (m->*(&vtkBlinnPhongMapperAccess::Primitives))[PrimitiveTriStrips].VAO == vao;
  }
  /// The index buffer of the triangles drawn with `vao` (triangles or strips), else null.
  static vtkOpenGLIndexBufferObject* TriangleIBO(
    vtkOpenGLPolyDataMapper* m, vtkOpenGLVertexArrayObject* vao)
  {
    vtkOpenGLHelper* prims = m->*(&vtkBlinnPhongMapperAccess::Primitives);
    for (int p : { PrimitiveTris, PrimitiveTriStrips })
    {
      if (vao && prims[p].VAO == vao)
      {
        return prims[p].IBO;
      }
    }
    return nullptr;
  }
  /// The triangles the mapper draws (its triangle and strip IBOs).
  static vtkIdType NumberOfTriangles(vtkOpenGLPolyDataMapper* m)
  {
    vtkOpenGLHelper* prims = m->*(&vtkBlinnPhongMapperAccess::Primitives);
    size_t indices = 0;
    for (int p : { PrimitiveTris, PrimitiveTriStrips })
    {
      indices += prims[p].IBO ? prims[p].IBO->IndexCount : 0;
    }
    return static_cast<vtkIdType>(indices / 3);
  }
  /// The VBO of a vertex attribute ("vertexMC", "scalarColor"), else null.
  static vtkOpenGLVertexBufferObject* VBO(vtkOpenGLPolyDataMapper* m, const char* attribute)
  {
    vtkOpenGLVertexBufferObjectGroup* vbos = m->*(&vtkBlinnPhongMapperAccess::VBOs);
    return vbos ? vbos->GetVBO(attribute) : nullptr;
  }
  /// When the mapper last built its buffers (its IBOs hold what it uploaded then).
  static vtkMTimeType BuildTime(vtkOpenGLPolyDataMapper* m)
  {
    return (m->*(&vtkBlinnPhongMapperAccess::VBOBuildTime)).GetMTime();
  }
  /// The index buffer of the mapper's triangles (not its strips).
  static vtkOpenGLIndexBufferObject* TrianglesIBO(
    vtkOpenGLPolyDataMapper* m, vtkOpenGLVertexArrayObject* vao)
  {
    vtkOpenGLHelper& tris = (m->*(&vtkBlinnPhongMapperAccess::Primitives))[PrimitiveTris];
    return vao && tris.VAO == vao ? tris.IBO : nullptr;
  }
  /// Whether the shader reads cell colours or normals by gl_PrimitiveID.
  static bool CellData(vtkOpenGLPolyDataMapper* m)
  {
    return m->*(&vtkBlinnPhongMapperAccess::HaveCellScalars) ||
      m->*(&vtkBlinnPhongMapperAccess::HaveCellNormals);
  }
  static bool DrawingVerticesOrSelection(vtkOpenGLPolyDataMapper* m)
  {
    return m->*(&vtkBlinnPhongMapperAccess::DrawingVertices) ||
      m->*(&vtkBlinnPhongMapperAccess::DrawingSelection) ||
      m->*(&vtkBlinnPhongMapperAccess::PointPicking);
  }
};

#endif
