// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongVisibilityStage.h"

#include "vtkBlinnPhongMapperAccess.h"

#include "vtkCamera.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

using vtkShadingCore::RayCounts;
using vtkShadingCore::ShadePoint;
using vtkShadingCore::ShadingFrequency;
using Clock = std::chrono::steady_clock;

namespace
{
// Shading points go to the ray service in blocks (their rays are traced with rtcOccluded1M).
struct VisibilityBatch
{
  const vtkShadingCore::RayService& Rays;
  RayCounts Counts;
  std::vector<ShadePoint> Points;
  std::vector<float*> Out;
  static constexpr size_t Size = 256;

  explicit VisibilityBatch(const vtkShadingCore::RayService& rays)
    : Rays(rays)
  {
  }
  void Add(const ShadePoint& sp, float* out)
  {
    this->Points.push_back(sp);
    this->Out.push_back(out);
    if (this->Points.size() == Size)
    {
      this->Flush();
    }
  }
  void Flush()
  {
    this->Rays.ComputeVisibility(
      this->Points.data(), this->Out.data(), this->Points.size(), this->Counts);
    this->Points.clear();
    this->Out.clear();
  }
};

// Ray counts added up from the threads of one vtkSMPTools::For.
class SharedCounts
{
public:
  void Add(const RayCounts& c)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Total += c;
  }
  const RayCounts& Get() const { return this->Total; }

private:
  std::mutex Mutex;
  RayCounts Total;
};

// Runs body(batch, i0, i1) over [begin, end) with vtkSMPTools, a batch per task, and returns
// the rays of all of them.
template <typename Body>
RayCounts TraceInBlocks(
  const vtkShadingCore::RayService& rays, vtkIdType begin, vtkIdType end, Body&& body)
{
  SharedCounts total;
  vtkSMPTools::For(begin, end,
    [&](vtkIdType i0, vtkIdType i1)
    {
      VisibilityBatch batch(rays);
      body(batch, i0, i1);
      batch.Flush();
      total.Add(batch.Counts);
    });
  return total.Get();
}

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}
}

//------------------------------------------------------------------------------
vtkBlinnPhongVisibilityStage::vtkBlinnPhongVisibilityStage() = default;
vtkBlinnPhongVisibilityStage::~vtkBlinnPhongVisibilityStage() = default;

//------------------------------------------------------------------------------
vtkBlinnPhongVisibilityStage::Counters vtkBlinnPhongVisibilityStage::Trace(
  vtkRenderer* ren, const vtkBlinnPhongScenePlan& plan, const Lighting& lighting, vtkObject* owner)
{
  Counters counters;
  this->ByProp.clear();
  if (!plan.Rays() || !this->UpdateScene(ren, plan, lighting, counters, owner))
  {
    return counters;
  }
  this->Stride = this->Rays->GetVisibilityStride();
  if (this->Stride == 0 || this->Traced.empty())
  {
    return counters;
  }
  const auto t0 = Clock::now();
  const size_t values = this->LayOut(ren, plan);
  if (values > static_cast<size_t>(std::numeric_limits<int>::max()))
  {
    vtkErrorWithObjectMacro(owner, << "The visibility buffer would need " << values
                                   << " values; shadows and ambient occlusion are off this frame.");
    return counters;
  }
  this->Values.assign(std::max<size_t>(values, 1), 1.0f);

  vtkCamera* cam = ren->GetActiveCamera();
  const glm::dvec3 eye(cam->GetPosition()[0], cam->GetPosition()[1], cam->GetPosition()[2]);
  RayCounts& counts = counters.Rays;
  if (plan.Frequency == ShadingFrequency::Fragment)
  {
    this->TracePixels(ren, counts);
  }
  else
  {
    for (size_t k = 0; k < this->Traced.size(); ++k)
    {
      if (this->Layouts[k].Kind == Layout::Triangle)
      {
        this->TraceTriangles(k, eye, counts);
      }
      else
      {
        this->TraceVertices(k, eye, counts);
      }
    }
  }
  counters.RayTime = Seconds(t0);
  if (this->Upload(ren, owner))
  {
    for (size_t k = 0; k < this->Traced.size(); ++k)
    {
      this->ByProp[this->Traced[k].Actor] = this->Layouts[k];
    }
  }
  return counters;
}

//------------------------------------------------------------------------------
// The ray service's scene: rebuilt only when the traced geometry changed, else only its
// lighting and effects are replaced.
bool vtkBlinnPhongVisibilityStage::UpdateScene(vtkRenderer* ren, const vtkBlinnPhongScenePlan& plan,
  const Lighting& lighting, Counters& counters, vtkObject* owner)
{
  std::vector<vtkShadingScene::SceneMesh> sources = vtkShadingScene::Meshes(ren);
  const bool sameGeometry = this->Rays && sources.size() == this->Traced.size() &&
    std::equal(sources.begin(), sources.end(), this->Traced.begin(),
      [](const vtkShadingScene::SceneMesh& a, const vtkShadingScene::SceneMesh& b)
      { return a.SameGeometry(b); });
  vtkShadingCore::ReferenceScene scene;
  for (int i = 0; i < plan.Lights; ++i)
  {
    scene.Lights.push_back((*lighting.Lights)[i].Light);
    scene.Lights.back().Mode = lighting.Falloff;
  }
  scene.Ambient = lighting.Ambient;
  scene.Terms.Ambient = plan.Ambient;
  scene.MinDistance = lighting.MinimumDistance;
  scene.Shadows = plan.Shadows;
  scene.AOSamples = plan.AO ? lighting.AmbientOcclusionSamples : 0;
  scene.AODistance = lighting.AmbientOcclusionDistance;
  if (sameGeometry)
  {
    this->Rays->SetLighting(scene);
    return true;
  }
  const auto t0 = Clock::now();
  vtkShadingScene::ReferenceMeshes(sources, scene.Meshes);
  this->Traced = sources;
  if (!this->Rays)
  {
    this->Rays.reset(new vtkShadingCore::RayService);
    this->Rays->SetErrorHandler(
      [owner](const std::string& message) { vtkErrorWithObjectMacro(owner, << message); });
  }
  if (!this->Rays->SetScene(scene))
  {
    vtkErrorWithObjectMacro(
      owner, << "The ray-traced scene could not be built: shadows and ambient occlusion are off.");
    this->Rays.reset();
    this->Traced.clear();
    return false;
  }
  counters.BVHBuilds = 1;
  counters.BVHBuildTime = Seconds(t0);
  return true;
}

//------------------------------------------------------------------------------
int32_t vtkBlinnPhongVisibilityStage::LastTriangle(size_t mesh) const
{
  return mesh + 1 < this->Traced.size() ? this->Rays->GetFirstTriangle(int32_t(mesh + 1))
                                        : this->Rays->GetNumberOfTriangles();
}

//------------------------------------------------------------------------------
// Where each mesh's shading points go in the buffer; returns the number of values.
size_t vtkBlinnPhongVisibilityStage::LayOut(vtkRenderer* ren, const vtkBlinnPhongScenePlan& plan)
{
  this->Layouts.assign(this->Traced.size(), PropLayout());
  const size_t stride = static_cast<size_t>(this->Stride);
  if (plan.Frequency == ShadingFrequency::Fragment)
  {
    int w = 0, h = 0, x0 = 0, y0 = 0;
    ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
    this->Viewport[0] = x0;
    this->Viewport[1] = y0;
    this->Viewport[2] = std::max(0, w);
    this->Viewport[3] = std::max(0, h);
    for (PropLayout& l : this->Layouts)
    {
      l.Kind = Layout::Pixel;
    }
    return static_cast<size_t>(this->Viewport[2]) * this->Viewport[3] * stride;
  }
  size_t values = 0;
  for (size_t k = 0; k < this->Traced.size(); ++k)
  {
    vtkPolyData* pd = this->Traced[k].Data;
    const bool normals = pd->GetPointData()->GetNormals() != nullptr;
    PropLayout& l = this->Layouts[k];
    l.Kind =
      plan.Frequency == ShadingFrequency::Vertex && normals ? Layout::Vertex : Layout::Triangle;
    l.Offset = static_cast<int>(values);
    l.StripOffset = static_cast<int>(this->Traced[k].PolygonTriangles);
    const int32_t tris = this->LastTriangle(k) - this->Rays->GetFirstTriangle(int32_t(k));
    values +=
      stride * (l.Kind == Layout::Vertex ? 2 * size_t(pd->GetNumberOfPoints()) : size_t(tris));
  }
  return values;
}

//------------------------------------------------------------------------------
// Fragment: primary rays through the pixel centres of the viewport (the inverse of the camera's
// composite projection, so perspective, parallel and off-axis cameras all work), a row at a
// time, then the visibility of each hit.
void vtkBlinnPhongVisibilityStage::TracePixels(vtkRenderer* ren, RayCounts& counts)
{
  const vtkShadingCore::RayService& rays = *this->Rays;
  vtkCamera* cam = ren->GetActiveCamera();
  const glm::dvec3 eye(cam->GetPosition()[0], cam->GetPosition()[1], cam->GetPosition()[2]);
  const int w = this->Viewport[2], h = this->Viewport[3];
  const size_t stride = static_cast<size_t>(this->Stride);
  float* out = this->Values.data();
  vtkNew<vtkMatrix4x4> inv;
  inv->DeepCopy(cam->GetCompositeProjectionTransformMatrix(
    h > 0 ? static_cast<double>(w) / h : 1.0, -1.0, 1.0));
  inv->Invert();
  const bool parallel = cam->GetParallelProjection() != 0;
  counts += TraceInBlocks(rays, 0, h,
    [&](VisibilityBatch& batch, vtkIdType j0, vtkIdType j1)
    {
      std::vector<glm::dvec3> origins(w), directions(w);
      std::vector<vtkShadingCore::PrimaryHit> hits(w);
      std::vector<int> column(w);
      for (vtkIdType j = j0; j < j1; ++j)
      {
        size_t n = 0;
        for (int i = 0; i < w; ++i)
        {
          const double x = 2.0 * (i + 0.5) / w - 1.0, y = 2.0 * (j + 0.5) / h - 1.0;
          double pn[4] = { x, y, -1.0, 1.0 }, pf[4] = { x, y, 1.0, 1.0 }, a[4], b[4];
          inv->MultiplyPoint(pn, a);
          inv->MultiplyPoint(pf, b);
          const glm::dvec3 na = glm::dvec3(a[0], a[1], a[2]) / a[3];
          const glm::dvec3 d = glm::dvec3(b[0], b[1], b[2]) / b[3] - na;
          const double len = glm::length(d);
          if (!(len > 0.0) || !std::isfinite(len))
          {
            ++batch.Counts.Skipped;
            continue;
          }
          origins[n] = parallel ? na : eye;
          directions[n] = d / len;
          column[n] = i;
          ++n;
        }
        rays.TracePrimary(origins.data(), directions.data(), n, hits.data(), batch.Counts);
        for (size_t k = 0; k < n; ++k)
        {
          if (hits[k].Mesh >= 0)
          {
            const size_t pix = static_cast<size_t>(j) * w + column[k];
            const uint64_t key = static_cast<uint64_t>(pix) | (uint64_t(1) << 63);
            batch.Add(rays.FragmentShadePoint(hits[k], origins[k], key), out + pix * stride);
          }
        }
      }
    });
}

//------------------------------------------------------------------------------
// Face (and Vertex without point normals): one point per triangle centroid.
void vtkBlinnPhongVisibilityStage::TraceTriangles(
  size_t mesh, const glm::dvec3& eye, RayCounts& counts)
{
  const vtkShadingCore::RayService& rays = *this->Rays;
  const int32_t first = rays.GetFirstTriangle(static_cast<int32_t>(mesh));
  float* base = this->Values.data() + this->Layouts[mesh].Offset;
  const size_t stride = static_cast<size_t>(this->Stride);
  counts += TraceInBlocks(rays, first, this->LastTriangle(mesh),
    [&](VisibilityBatch& batch, vtkIdType t0, vtkIdType t1)
    {
      for (vtkIdType t = t0; t < t1; ++t)
      {
        batch.Add(rays.FaceShadePoint(static_cast<int32_t>(t), eye), base + (t - first) * stride);
      }
    });
}

//------------------------------------------------------------------------------
// Vertex: only the sides the triangles facing the eye (or away from it) need; a vertex shared by
// front- and back-facing triangles gets both, most get one.
void vtkBlinnPhongVisibilityStage::TraceVertices(
  size_t mesh, const glm::dvec3& eye, RayCounts& counts)
{
  const vtkShadingCore::RayService& rays = *this->Rays;
  const int32_t first = rays.GetFirstTriangle(static_cast<int32_t>(mesh));
  const int32_t last = this->LastTriangle(mesh);
  const vtkIdType npts = this->Traced[mesh].Data->GetNumberOfPoints();
  std::vector<unsigned char> sides(static_cast<size_t>(npts), 0);
  std::vector<glm::dvec3> fallback(static_cast<size_t>(npts), glm::dvec3(0.0, 0.0, 1.0));
  for (int32_t t = first; t < last; ++t)
  {
    const ShadePoint f = rays.FaceShadePoint(t, eye);
    const bool back = glm::dot(f.N, f.Ng) < 0.0;
    for (uint32_t v : rays.TriangleVertices(t))
    {
      if (sides[v] == 0)
      {
        fallback[v] = f.Ng;
      }
      sides[v] |= back ? 2 : 1;
    }
  }
  float* base = this->Values.data() + this->Layouts[mesh].Offset;
  const size_t stride = static_cast<size_t>(this->Stride);
  counts += TraceInBlocks(rays, 0, npts,
    [&](VisibilityBatch& batch, vtkIdType v0, vtkIdType v1)
    {
      for (vtkIdType v = v0; v < v1; ++v)
      {
        for (int side = 0; side < 2; ++side)
        {
          if (sides[v] & (1 << side))
          {
            batch.Add(rays.VertexShadePoint(static_cast<int32_t>(mesh), static_cast<uint32_t>(v),
                        side == 1, fallback[v]),
              base + (2 * v + side) * stride);
          }
        }
      }
    });
}

//------------------------------------------------------------------------------
// Uploads the values as a float buffer texture that every rewritten stage can texelFetch.
bool vtkBlinnPhongVisibilityStage::Upload(vtkRenderer* ren, vtkObject* owner)
{
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!win)
  {
    return false;
  }
  if (!this->Buffer)
  {
    this->Buffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->Buffer->SetType(vtkOpenGLBufferObject::TextureBuffer);
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Texture->SetContext(win);
  GLint maxTexels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
  if (this->Values.size() > static_cast<size_t>(std::max(0, maxTexels)))
  {
    vtkErrorWithObjectMacro(owner, << "The visibility buffer needs " << this->Values.size()
                                   << " values, more than this OpenGL's buffer textures hold ("
                                   << maxTexels
                                   << "); shadows and ambient occlusion are off this frame.");
    return false;
  }
  if (!this->Buffer->Upload(this->Values, vtkOpenGLBufferObject::TextureBuffer) ||
    !this->Texture->CreateTextureBuffer(
      static_cast<unsigned int>(this->Values.size()), 1, VTK_FLOAT, this->Buffer))
  {
    vtkErrorWithObjectMacro(
      owner, << "Could not upload the visibility buffer (" << this->Values.size()
             << " values); shadows and ambient occlusion are off this frame.");
    return false;
  }
  this->Texture->Activate();
  this->TextureActive = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongVisibilityStage::ApplyUniforms(vtkShaderProgram* program,
  vtkAbstractMapper* mapper, vtkProp* prop, vtkOpenGLVertexArrayObject* vao, vtkObject* owner)
{
  if (!program->IsUniformUsed("bpVisOffset"))
  {
    return;
  }
  // Which layout this program reads (its frequency), and where this prop's points are.
  const Layout layout = program->IsUniformUsed("bpVisViewportSize")
    ? Layout::Pixel
    : (program->IsUniformUsed("bpVisPrimitiveOffset") ? Layout::Triangle : Layout::Vertex);
  auto it = this->ByProp.find(prop);
  const bool found = this->TextureActive && it != this->ByProp.end() && it->second.Kind == layout;
  program->SetUniformi("bpVisOffset", found ? it->second.Offset : -1);
  program->SetUniformi("bpVisStride", std::max(1, this->Stride));
  if (this->TextureActive)
  {
    program->SetUniformi("bpVisibility", this->Texture->GetTextureUnit());
  }
  int primitiveOffset = 0;
  vtkOpenGLPolyDataMapper* pdm = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  if (found && layout == Layout::Triangle && pdm && vtkBlinnPhongMapperAccess::IsStrips(pdm, vao))
  {
    primitiveOffset = it->second.StripOffset;
  }
  program->SetUniformi("bpVisPrimitiveOffset", primitiveOffset);
  program->SetUniform2i("bpVisViewportOrigin", this->Viewport);
  program->SetUniform2i("bpVisViewportSize", this->Viewport + 2);
  if (!found && !this->WarnedComposite && vtkCompositePolyDataMapper2::SafeDownCast(mapper))
  {
    vtkWarningWithObjectMacro(owner,
      "Composite data sets are not in the ray-traced scene: they cast no shadows"
      " and are not shadowed.");
    this->WarnedComposite = true;
  }
}

//------------------------------------------------------------------------------
void vtkBlinnPhongVisibilityStage::EndFrame()
{
  if (this->TextureActive)
  {
    this->Texture->Deactivate();
    this->TextureActive = false;
  }
}

//------------------------------------------------------------------------------
void vtkBlinnPhongVisibilityStage::ReleaseGraphicsResources(vtkWindow* w)
{
  // The Embree device and scene go with the GL objects (the next frame rebuilds them).
  this->Rays.reset();
  this->Traced.clear();
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(w);
  }
  if (this->Buffer)
  {
    this->Buffer->ReleaseGraphicsResources();
  }
}
