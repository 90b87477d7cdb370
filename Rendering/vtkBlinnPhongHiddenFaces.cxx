// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongHiddenFaces.h"

#include "vtkBlinnPhongMapperAccess.h"
#include "vtkShadingHiddenFaces.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

struct vtkBlinnPhongHiddenFaces::Entry
{
  vtkWeakPointer<vtkOpenGLPolyDataMapper> Mapper;
  vtkOpenGLIndexBufferObject* IBO = nullptr;
  vtkMTimeType Build = 0; // the mapper build whose indices these are
  unsigned long Seen = 0; // the last frame (+1) that drew it
  int Frames = 0;         // frames that drew this build
  bool Analysed = false;
  std::vector<uint32_t> Indices; // the mapper's own
  vtkShadingCore::HiddenFaces Faces;
  bool HaveVisible = false;
  glm::dvec3 Eye{ 0.0 };
  bool KeepIds = false;
  std::vector<uint32_t> Visible; // for Eye and KeepIds
  size_t Hidden = 0;
  bool InBuffer = false;  // the IBO's front holds Visible
  size_t Overwritten = 0; // indices of the IBO's front that are not the mapper's
};

namespace
{
// The eye in the mesh's coordinates, when the draw qualifies (see the header).
bool Qualifies(vtkOpenGLPolyDataMapper* pdm, vtkProp* prop, vtkRenderer* ren, glm::dvec3& eye)
{
  vtkActor* actor = vtkActor::SafeDownCast(prop);
  vtkCamera* cam = ren ? ren->GetActiveCamera() : nullptr;
  vtkPolyData* input = pdm->GetInput();
  vtkOpenGLVertexBufferObject* vbo = vtkBlinnPhongMapperAccess::VBO(pdm, "vertexMC");
  // (A hardware selector reads cell ids from gl_PrimitiveID: the mapper's own numbering.)
  if (!actor || !cam || !input || !vbo || !ren->GetRenderWindow() || ren->GetSelector() ||
    std::strcmp(pdm->GetClassName(), "vtkOpenGLPolyDataMapper") != 0 ||
    vtkBlinnPhongMapperAccess::DrawingVerticesOrSelection(pdm) ||
    pdm->GetNumberOfClippingPlanes() > 0 ||
    input->GetNumberOfPoints() != static_cast<vtkIdType>(vbo->GetNumberOfTuples()) ||
    actor->IsRenderingTranslucentPolygonalGeometry() || actor->HasTranslucentPolygonalGeometry() ||
    actor->GetProperty()->GetRepresentation() != VTK_SURFACE ||
    actor->GetProperty()->GetFrontfaceCulling() || cam->GetParallelProjection() ||
    cam->GetUseOffAxisProjection() || ren->GetRenderWindow()->GetStereoRender())
  {
    return false;
  }
  double e[4] = { 0.0, 0.0, 0.0, 1.0 };
  cam->GetPosition(e);
  vtkMatrix4x4* m = actor->GetMatrix();
  if (m && !m->IsIdentity())
  {
    vtkNew<vtkMatrix4x4> inverse;
    vtkMatrix4x4::Invert(m, inverse);
    inverse->MultiplyPoint(e, e);
    if (!(e[3] != 0.0))
    {
      return false;
    }
    e[0] /= e[3];
    e[1] /= e[3];
    e[2] /= e[3];
  }
  eye = glm::dvec3(e[0], e[1], e[2]);
  return std::isfinite(eye.x) && std::isfinite(eye.y) && std::isfinite(eye.z);
}

bool Write(vtkOpenGLIndexBufferObject* ibo, const std::vector<uint32_t>& indices, size_t count)
{
  if (count == 0)
  {
    return true;
  }
  if (!ibo->Bind())
  {
    return false;
  }
  glBufferSubData(
    GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(count * sizeof(uint32_t)), indices.data());
  ibo->Release();
  return true;
}

// The mapper's triangles (read back from its index buffer) and its points; then the analysis.
void Analyse(vtkOpenGLPolyDataMapper* pdm, vtkOpenGLIndexBufferObject* ibo,
  std::vector<uint32_t>& indices, vtkShadingCore::HiddenFaces& faces)
{
  const size_t count = ibo->IndexCount;
  vtkPoints* pts = pdm->GetInput()->GetPoints();
  if (count == 0 || count % 3 != 0 || !pts || !ibo->Bind())
  {
    return;
  }
  indices.resize(count);
  glGetBufferSubData(
    GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(count * sizeof(uint32_t)), indices.data());
  ibo->Release();
  std::vector<glm::dvec3> points(static_cast<size_t>(pts->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    pts->GetPoint(i, &points[static_cast<size_t>(i)].x);
  }
  std::vector<glm::u32vec3> triangles(count / 3);
  std::memcpy(triangles.data(), indices.data(), count * sizeof(uint32_t));
  if (!faces.Build(points, triangles))
  {
    std::vector<uint32_t>().swap(indices);
  }
}
}

vtkBlinnPhongHiddenFaces::vtkBlinnPhongHiddenFaces() = default;
vtkBlinnPhongHiddenFaces::~vtkBlinnPhongHiddenFaces() = default;

//------------------------------------------------------------------------------
void vtkBlinnPhongHiddenFaces::Apply(vtkShaderProgram* program, vtkAbstractMapper* mapper,
  vtkProp* prop, vtkOpenGLVertexArrayObject* vao, vtkRenderer* renderer, bool enabled)
{
  vtkOpenGLPolyDataMapper* pdm = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  vtkOpenGLIndexBufferObject* ibo =
    pdm ? vtkBlinnPhongMapperAccess::TrianglesIBO(pdm, vao) : nullptr;
  if (!ibo)
  {
    return; // not the mapper's triangles
  }
  auto it = this->Entries.find(pdm);
  Entry* e = it != this->Entries.end() ? it->second.get() : nullptr;
  if (e && e->Mapper != pdm)
  {
    *e = Entry(); // a mapper deleted, and a new one at its address
    e->Mapper = pdm;
  }
  glm::dvec3 eye;
  if (!enabled || !Qualifies(pdm, prop, renderer, eye))
  {
    if (e)
    {
      this->Restore(*e); // e.g. the same mapper drawn by a translucent actor
    }
    return;
  }
  if (!e)
  {
    e = (this->Entries[pdm] = std::unique_ptr<Entry>(new Entry)).get();
    e->Mapper = pdm;
  }
  const vtkMTimeType build = vtkBlinnPhongMapperAccess::BuildTime(pdm);
  if (e->Build != build || e->IBO != ibo)
  {
    // A new build: the mapper wrote its own indices and count. Start again.
    const vtkWeakPointer<vtkOpenGLPolyDataMapper> keep = e->Mapper;
    *e = Entry();
    e->Mapper = keep;
    e->Build = build;
    e->IBO = ibo;
  }
  if (e->Seen != this->Frame + 1)
  {
    e->Seen = this->Frame + 1;
    ++e->Frames;
  }
  if (!e->Analysed)
  {
    if (e->Frames < 2)
    {
      return; // not before the build is drawn a second time
    }
    e->Analysed = true;
    ++this->Analyses;
    Analyse(pdm, ibo, e->Indices, e->Faces);
  }
  const int side = e->Faces.Side(eye);
  if (side == 0 || e->Indices.size() != 3 * e->Faces.GetNumberOfTriangles())
  {
    this->Restore(*e);
    return;
  }
  // A draw that reads per-triangle data by gl_PrimitiveID (the visibility of Face with rays,
  // VTK's cell colours and normals) keeps every triangle's place: skipped ones become degenerate.
  const bool keepIds =
    program->IsUniformUsed("bpVisPrimitiveOffset") || vtkBlinnPhongMapperAccess::CellData(pdm);
  if (!e->HaveVisible || eye != e->Eye || keepIds != e->KeepIds)
  {
    e->Hidden = e->Faces.Select(eye, side, e->Indices, e->Visible, keepIds);
    e->Eye = eye;
    e->KeepIds = keepIds;
    e->HaveVisible = true;
    e->InBuffer = false;
  }
  if (!e->InBuffer)
  {
    if (!Write(ibo, e->Visible, e->Visible.size()))
    {
      return;
    }
    e->InBuffer = true;
    e->Overwritten = std::max(e->Overwritten, e->Visible.size());
  }
  ibo->IndexCount = e->Visible.size();
  this->Skipped += static_cast<vtkIdType>(e->Hidden);
}

//------------------------------------------------------------------------------
// The mapper's own indices and count back (unless it has rebuilt them itself since).
void vtkBlinnPhongHiddenFaces::Restore(Entry& e)
{
  vtkOpenGLPolyDataMapper* pdm = e.Mapper;
  if (e.Overwritten > 0 && pdm && vtkBlinnPhongMapperAccess::BuildTime(pdm) == e.Build)
  {
    if (Write(e.IBO, e.Indices, e.Overwritten))
    {
      e.IBO->IndexCount = e.Indices.size();
    }
  }
  e.Overwritten = 0;
  e.InBuffer = false;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongHiddenFaces::EndFrame()
{
  for (auto it = this->Entries.begin(); it != this->Entries.end();)
  {
    this->Restore(*it->second);
    // A mapper gone, or not drawn for a while: forgotten.
    if (!it->second->Mapper || it->second->Seen + 64 < this->Frame + 1)
    {
      it = this->Entries.erase(it);
    }
    else
    {
      ++it;
    }
  }
  this->SkippedLastFrame = this->Skipped;
  this->Skipped = 0;
  ++this->Frame;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongHiddenFaces::Clear()
{
  for (auto& kv : this->Entries)
  {
    this->Restore(*kv.second);
  }
  this->Entries.clear();
}

//------------------------------------------------------------------------------
size_t vtkBlinnPhongHiddenFaces::GetMemory() const
{
  size_t bytes = 0;
  for (const auto& kv : this->Entries)
  {
    const Entry& e = *kv.second;
    bytes += (e.Indices.capacity() + e.Visible.capacity()) * sizeof(uint32_t) + e.Faces.GetMemory();
  }
  return bytes;
}
