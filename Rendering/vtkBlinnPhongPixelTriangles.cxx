// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongPixelTriangles.h"

#include "vtkShadingRayService.h"
#include "vtkShadingTestHooks.h"

#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtkType.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cstring>

namespace
{
// Each fragment writes its triangle's concatenated index + 1 as four bytes: each vertex of the
// triangle carries them as a normalized RGBA8 attribute (k / 255 reads back as k exactly), flat.
// (Not gl_PrimitiveID: llvmpipe's primitive-id path costs a third more than the draw itself.)
const char* const kVertexShader = R"(//VTK::System::Dec
in vec3 vertexMC;
in vec4 triangleId;
flat out vec4 idColor;
uniform mat4 MCDCMatrix;
void main()
{
  idColor = triangleId;
  gl_Position = MCDCMatrix * vec4(vertexMC, 1.0);
}
)";
const char* const kFragmentShader = R"(//VTK::System::Dec
//VTK::Output::Dec
flat in vec4 idColor;
void main()
{
  gl_FragData[0] = idColor;
}
)";

bool LittleEndian()
{
  const uint32_t one = 1u;
  uint8_t first;
  std::memcpy(&first, &one, 1);
  return first == 1u;
}

// Model (re-centred on `c`) to clip: worldToClip * translate(c), composed in double and written
// column-major for GL.
void ModelToClip(const double worldToClip[16], const glm::dvec3& c, float mcdc[16])
{
  for (int r = 0; r < 4; ++r)
  {
    const double* row = worldToClip + 4 * r;
    const double t = row[0] * c.x + row[1] * c.y + row[2] * c.z + row[3];
    const double m[4] = { row[0], row[1], row[2], t };
    for (int col = 0; col < 4; ++col)
    {
      mcdc[4 * col + r] = static_cast<float>(m[col]);
    }
  }
}
}

//------------------------------------------------------------------------------
vtkBlinnPhongPixelTriangles::vtkBlinnPhongPixelTriangles() = default;
vtkBlinnPhongPixelTriangles::~vtkBlinnPhongPixelTriangles() = default;

//------------------------------------------------------------------------------
// The scene's triangles as float vertices re-centred on the ray service's centre, three per
// triangle in the concatenated order, each followed by the triangle's index + 1 as four bytes
// (in the slot of a fourth float).
bool vtkBlinnPhongPixelTriangles::Upload(const vtkShadingCore::RayService& rays)
{
  const auto& meshes = rays.GetScene().Meshes;
  const glm::dvec3 center = rays.GetCenter();
  std::vector<float> data(12 * static_cast<size_t>(rays.GetNumberOfTriangles()));
  size_t at = 0;
  for (int32_t k = 0; k < static_cast<int32_t>(meshes.size()); ++k)
  {
    const int32_t first = rays.GetFirstTriangle(k), end = rays.GetEndTriangle(k);
    for (int32_t g = first; g < end; ++g)
    {
      const uint32_t id = static_cast<uint32_t>(g) + 1u; // little-endian bytes: R is the lowest
      const uint8_t bytes[4] = { uint8_t(id), uint8_t(id >> 8), uint8_t(id >> 16),
        uint8_t(id >> 24) };
      for (const uint32_t v : rays.TriangleVertices(g))
      {
        const glm::dvec3 p = meshes[k].Points[v] - center;
        data[at++] = static_cast<float>(p.x);
        data[at++] = static_cast<float>(p.y);
        data[at++] = static_cast<float>(p.z);
        std::memcpy(&data[at++], bytes, 4);
      }
    }
  }
  if (!this->Vertices)
  {
    this->Vertices = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->Vertices->SetType(vtkOpenGLBufferObject::ArrayBuffer);
  }
  return !data.empty() && this->Vertices->Upload(data, vtkOpenGLBufferObject::ArrayBuffer);
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongPixelTriangles::Render(vtkOpenGLRenderWindow* win,
  const vtkShadingCore::RayService& rays, unsigned long long scene,
  const std::vector<int32_t>& meshes, const double worldToClip[16], int w, int h,
  std::vector<uint32_t>& ids, const glm::dvec3* eye)
{
  this->Hidden = 0;
  if (!win || w <= 0 || h <= 0 || rays.GetNumberOfTriangles() <= 0)
  {
    return false;
  }
  if (this->Context != win)
  {
    this->ReleaseGraphicsResources(this->Context);
    this->Context = win;
  }
  if (this->Scene != scene || !this->Vertices)
  {
    this->Scene = 0;
    if (!this->Upload(rays))
    {
      return false;
    }
    this->Scene = scene;
  }
  vtkOpenGLState* state = win->GetState();
  vtkShaderProgram* program =
    win->GetShaderCache()->ReadyShaderProgram(kVertexShader, kFragmentShader, "");
  if (!program)
  {
    return false;
  }
  float mcdc[16];
  ModelToClip(worldToClip, rays.GetCenter(), mcdc);
  program->SetUniformMatrix4x4("MCDCMatrix", mcdc);

  state->PushFramebufferBindings();
  if (!this->Target || this->Size[0] != w || this->Size[1] != h)
  {
    if (this->Target)
    {
      this->Target->ReleaseGraphicsResources(win);
    }
    this->Target = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Target->SetContext(win);
    if (!this->Target->PopulateFramebuffer(w, h, true, 1, VTK_UNSIGNED_CHAR, true, 32, 0))
    {
      state->PopFramebufferBindings();
      this->Target = nullptr;
      return false;
    }
    this->Size[0] = w;
    this->Size[1] = h;
  }
  this->Target->Bind();
  this->Target->ActivateDrawBuffer(0);
  this->Target->ActivateReadBuffer(0);
  {
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglScissor scissor(state);
    vtkOpenGLState::ScopedglClearColor clearColor(state);
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
    vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
    vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
    state->vtkglViewport(0, 0, w, h);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglDisable(GL_BLEND);
    state->vtkglDisable(GL_CULL_FACE);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LESS);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    state->vtkglClearDepth(1.0);
    state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    if (!this->Array)
    {
      this->Array = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    }
    this->Array->Bind();
    this->Array->AddAttributeArray(
      program, this->Vertices, "vertexMC", 0, 4 * sizeof(float), VTK_FLOAT, 3, false);
    this->Array->AddAttributeArray(program, this->Vertices, "triangleId", 3 * sizeof(float),
      4 * sizeof(float), VTK_UNSIGNED_CHAR, 4, true);
    if (!this->CullAndDraw(rays, meshes, eye))
    {
      for (const int32_t k : meshes)
      {
        const int32_t first = rays.GetFirstTriangle(k), end = rays.GetEndTriangle(k);
        if (end > first)
        {
          glDrawArrays(GL_TRIANGLES, 3 * first, 3 * (end - first));
        }
      }
    }
    this->Array->Release();

    ids.resize(static_cast<size_t>(w) * h);
    // (RGBA8 rows are 4-byte aligned: GL's default pack alignment fits.)
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, ids.data());
  }
  state->PopFramebufferBindings();
  if (!LittleEndian())
  {
    for (uint32_t& id : ids) // R, G, B, A are the id's bytes from the lowest
    {
      const uint8_t* b = reinterpret_cast<const uint8_t*>(&id);
      id = uint32_t(b[0]) | (uint32_t(b[1]) << 8) | (uint32_t(b[2]) << 16) | (uint32_t(b[3]) << 24);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// With an eye and a mesh whose back faces hide: one glDrawElements over the triangles that may
// be seen (the vertices' bound array, three per triangle). False (nothing drawn) otherwise.
bool vtkBlinnPhongPixelTriangles::CullAndDraw(
  const vtkShadingCore::RayService& rays, const std::vector<int32_t>& meshes, const glm::dvec3* eye)
{
  if (!eye || vtkShadingCore::TestHooks::DrawAllBackFaces() ||
    std::none_of(
      meshes.begin(), meshes.end(), [&](int32_t k) { return rays.BackFaceSide(k, *eye) != 0; }))
  {
    return false;
  }
  this->Drawn.clear();
  for (const int32_t k : meshes)
  {
    const int side = rays.BackFaceSide(k, *eye);
    for (int32_t g = rays.GetFirstTriangle(k); g < rays.GetEndTriangle(k); ++g)
    {
      if (rays.HiddenFromEye(g, *eye, side))
      {
        ++this->Hidden;
        continue;
      }
      const uint32_t v = 3u * static_cast<uint32_t>(g);
      this->Drawn.insert(this->Drawn.end(), { v, v + 1u, v + 2u });
    }
  }
  if (!this->Indices)
  {
    this->Indices = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->Indices->SetType(vtkOpenGLBufferObject::ElementArrayBuffer);
  }
  if (this->Drawn.empty())
  {
    return true; // every triangle hidden: nothing to draw
  }
  if (!this->Indices->Upload(this->Drawn, vtkOpenGLBufferObject::ElementArrayBuffer) ||
    !this->Indices->Bind())
  {
    this->Hidden = 0;
    return false;
  }
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(this->Drawn.size()), GL_UNSIGNED_INT, nullptr);
  this->Indices->Release();
  return true;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongPixelTriangles::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->Target)
  {
    this->Target->ReleaseGraphicsResources(w);
    this->Target = nullptr;
  }
  if (this->Array)
  {
    this->Array->ReleaseGraphicsResources();
    this->Array = nullptr;
  }
  if (this->Vertices)
  {
    this->Vertices->ReleaseGraphicsResources();
    this->Vertices = nullptr;
  }
  if (this->Indices)
  {
    this->Indices->ReleaseGraphicsResources();
    this->Indices = nullptr;
  }
  this->Scene = 0;
  this->Size[0] = this->Size[1] = 0;
  this->Context = nullptr;
}
