// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongVisibilityStage.h"

#include "vtkBlinnPhongMapperAccess.h"
#include "vtkBlinnPhongVisibilityBatch.h"
#include "vtkShadingSceneExtras.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

using vtkShadingCore::ShadingFrequency;
using Clock = std::chrono::steady_clock;

using vtkBlinnPhongVisibility::TraceInBlocks;
using vtkBlinnPhongVisibility::VisibilityBatch;

namespace
{
// Where a prop's layout is found: its property keys (created when `create`), shared with the
// device actor some actors draw through, else the prop itself.
const void* PropKey(vtkProp* prop, bool create)
{
  if (!prop->GetPropertyKeys() && create)
  {
    vtkNew<vtkInformation> keys;
    prop->SetPropertyKeys(keys);
  }
  return prop->GetPropertyKeys() ? static_cast<const void*>(prop->GetPropertyKeys())
                                 : static_cast<const void*>(prop);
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
void vtkBlinnPhongVisibilityStage::SetOccluders(vtkPolyData* occluders)
{
  this->Occluders = occluders;
}

vtkPolyData* vtkBlinnPhongVisibilityStage::GetOccluders() const
{
  return this->Occluders;
}

//------------------------------------------------------------------------------
vtkBlinnPhongVisibilityStage::Counters vtkBlinnPhongVisibilityStage::Trace(vtkRenderer* ren,
  const vtkBlinnPhongScenePlan& plan, const Lighting& lighting, const Options& options,
  vtkObject* owner)
{
  Counters counters;
  ++this->Frames;
  this->ByProp.clear();
  this->Composite.BeginFrame();
  if (!plan.Rays() && ren->VisibleActorCount() == 0)
  {
    this->ReleaseCache(); // the scene's geometry went away
  }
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
  // Culling serves points on one triangle: Fragment's, and Face's (Vertex's have none).
  this->CullShadows(options.CullShadows,
    std::any_of(this->Layouts.begin(), this->Layouts.end(),
      [](const PropLayout& l) { return l.Kind != Layout::Vertex; }),
    counters);
  if (values > static_cast<size_t>(std::numeric_limits<int>::max()))
  {
    vtkErrorWithObjectMacro(owner, << "The visibility buffer would need " << values
                                   << " values; shadows and ambient occlusion are off this frame.");
    return counters;
  }
  this->ValuesChanged = this->Values.size() != std::max<size_t>(values, 1);
  if (this->ValuesChanged)
  {
    this->Values.assign(std::max<size_t>(values, 1), 1.0f);
  }
  this->Cache.BeginFrame(
    vtkBlinnPhongVisibilityCache::LightingKey(this->Rays->GetScene(), this->Opacities),
    options.Cache ? options.MaximumCacheBytes : 0);
  using Kind = vtkBlinnPhongVisibilityCache::Kind;
  vtkCamera* cam = ren->GetActiveCamera();
  const glm::dvec3 eye(cam->GetPosition()[0], cam->GetPosition()[1], cam->GetPosition()[2]);
  if (plan.Frequency == ShadingFrequency::Fragment)
  {
    this->Rays->PrepareFacing(); // the points' face normals from a table
    this->TracePixels(ren, this->Cache.Acquire(Kind::Pixels, values / this->Stride, this->Stride),
      options.RasterPoints, counters);
  }
  else
  {
    this->Rays->PrepareFacing(); // the per-frame side tests read a table
    for (size_t k = 0; k < this->Traced.size(); ++k)
    {
      if (this->Layouts[k].Kind == Layout::Triangle)
      {
        const size_t points = 2 * size_t(this->Rays->GetNumberOfTriangles());
        this->TraceTriangles(
          k, eye, this->Cache.Acquire(Kind::Triangles, points, this->Stride), counters);
      }
      else
      {
        const size_t points = 2 * this->VertexBase.back();
        this->TraceVertices(
          k, eye, this->Cache.Acquire(Kind::Vertices, points, this->Stride), counters);
      }
    }
    if (this->ValuesChanged)
    {
      this->ValuesStamp = this->Cache.NextStamp();
    }
    this->UploadData = &this->Values;
    this->UploadStamp = this->ValuesStamp;
  }
  counters.RayTime = Seconds(t0);
  if (this->Upload(ren, options.MaximumBufferValues, owner))
  {
    for (size_t k = 0; k < this->Traced.size(); ++k)
    {
      // A composite data set's blocks at Face and Vertex: found in its helpers' numbering.
      const void* key = PropKey(this->Traced[k].Actor, true);
      const PropLayout& l = this->Layouts[k];
      if (this->Traced[k].Block && l.Kind != Layout::Pixel)
      {
        vtkBlinnPhongCompositeLayout::Block b;
        b.Data = this->Traced[k].Data;
        b.Vertex = l.Kind == Layout::Vertex;
        b.Offset = l.Offset;
        b.Points = static_cast<int>(b.Data->GetNumberOfPoints());
        b.Triangles =
          this->Rays->GetEndTriangle(int32_t(k)) - this->Rays->GetFirstTriangle(int32_t(k));
        b.StripOffset = l.StripOffset;
        this->Composite.Add(key, b);
        continue;
      }
      this->ByProp[key] = l;
    }
  }
  return counters;
}

//------------------------------------------------------------------------------
// The visible, lit surface actors with poly data (the scene reader's Meshes) and their opacity.
std::vector<vtkShadingScene::SceneMesh> vtkBlinnPhongVisibilityStage::CollectSceneGeometry(
  vtkRenderer* ren, std::vector<double>& opacities)
{
  std::vector<vtkShadingScene::SceneMesh> sources = vtkShadingScene::Meshes(ren);
  opacities.clear();
  for (const vtkShadingScene::SceneMesh& m : sources)
  {
    opacities.push_back(m.Actor->GetProperty()->GetOpacity());
  }
  return sources;
}

//------------------------------------------------------------------------------
// The ray service's scene: rebuilt only when the traced geometry changed (the cache is then
// cleared), else only its lighting and effects are replaced.
bool vtkBlinnPhongVisibilityStage::UpdateScene(vtkRenderer* ren, const vtkBlinnPhongScenePlan& plan,
  const Lighting& lighting, Counters& counters, vtkObject* owner)
{
  std::vector<vtkShadingScene::SceneMesh> sources = CollectSceneGeometry(ren, this->Opacities);
  const bool sameGeometry = this->Rays && this->Opacities == this->TracedOpacities &&
    sources.size() == this->Traced.size() &&
    std::equal(sources.begin(), sources.end(), this->Traced.begin(),
      [](const vtkShadingScene::SceneMesh& a, const vtkShadingScene::SceneMesh& b)
      { return a.SameGeometry(b); }) &&
    this->TracedOccluders == (this->Occluders ? this->Occluders->GetMTime() : 0);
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
  this->ReleaseCache(); // new geometry (or none): every value is stale
  const auto t0 = Clock::now();
  vtkShadingScene::ReferenceMeshes(sources, scene.Meshes);
  vtkShadingScene::AppendOccluders(this->Occluders, scene.Meshes);
  this->TracedOccluders = this->Occluders ? this->Occluders->GetMTime() : 0;
  this->Traced = sources;
  this->TracedOpacities = this->Opacities;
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
  ++this->SceneStamp;
  this->VertexState.clear(); // other meshes
  return true;
}

//------------------------------------------------------------------------------
// Shadow culling: the (triangle, light) pairs no ray of which can be blocked, classified in
// parallel when a frame `needs` them and the geometry or the lights' geometry changed (else
// kept, also through frames that do not need them), or forgotten when off.
void vtkBlinnPhongVisibilityStage::CullShadows(bool enabled, bool needed, Counters& counters)
{
  vtkShadingCore::RayService& rays = *this->Rays;
  if (!enabled)
  {
    rays.ReleaseShadowCulling();
    return;
  }
  if (!needed)
  {
    return;
  }
  const auto t0 = Clock::now();
  if (rays.PrepareShadowCulling())
  {
    vtkSMPTools::For(0, rays.GetNumberOfTriangles(),
      [&](vtkIdType b, vtkIdType e)
      { rays.CullShadows(static_cast<int32_t>(b), static_cast<int32_t>(e)); });
    counters.ShadowCullings = 1;
    counters.ShadowCullingTime = Seconds(t0);
  }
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
    // One layer of pixels for the opaque surfaces, then one per translucent mesh.
    const size_t layer = static_cast<size_t>(this->Viewport[2]) * this->Viewport[3] * stride;
    this->PixelLayers.assign(1, vtkShadingCore::RayService::AllMeshes);
    for (size_t k = 0; k < this->Layouts.size(); ++k)
    {
      this->Layouts[k].Kind = Layout::Pixel;
      if (this->Rays->HasTransmission() && this->TracedOpacities[k] < 1.0)
      {
        this->PixelLayers[0] = vtkShadingCore::RayService::OpaqueMeshes;
        this->Layouts[k].Offset = static_cast<int>(this->PixelLayers.size() * layer);
        this->PixelLayers.push_back(static_cast<int32_t>(k));
      }
    }
    return this->PixelLayers.size() * layer;
  }
  size_t values = 0;
  this->VertexBase.assign(1, 0);
  for (size_t k = 0; k < this->Traced.size(); ++k)
  {
    vtkPolyData* pd = this->Traced[k].Data;
    this->VertexBase.push_back(this->VertexBase.back() + size_t(pd->GetNumberOfPoints()));
    const bool normals = pd->GetPointData()->GetNormals() != nullptr;
    PropLayout& l = this->Layouts[k];
    l.Kind =
      plan.Frequency == ShadingFrequency::Vertex && normals ? Layout::Vertex : Layout::Triangle;
    l.Offset = static_cast<int>(values);
    l.StripOffset = static_cast<int>(this->Traced[k].PolygonTriangles);
    const int32_t tris =
      this->Rays->GetEndTriangle(int32_t(k)) - this->Rays->GetFirstTriangle(int32_t(k));
    values +=
      stride * (l.Kind == Layout::Vertex ? 2 * size_t(pd->GetNumberOfPoints()) : size_t(tris));
  }
  return values;
}

//------------------------------------------------------------------------------
// Copies a point's `stride` values to `to`, noting whether they changed.
void vtkBlinnPhongVisibilityStage::Put(const float* from, float* to)
{
  if (!std::equal(from, from + this->Stride, to))
  {
    std::copy(from, from + this->Stride, to);
    this->ValuesChanged = true;
  }
}

//------------------------------------------------------------------------------
// Face (and Vertex without point normals): one point per triangle centroid, on the side of the
// triangle that faces the eye. Only the (triangle, side) points the table does not know are
// traced.
void vtkBlinnPhongVisibilityStage::TraceTriangles(
  size_t mesh, const glm::dvec3& eye, Table* table, Counters& counters)
{
  const vtkShadingCore::RayService& rays = *this->Rays;
  const int32_t first = rays.GetFirstTriangle(static_cast<int32_t>(mesh));
  const int32_t last = rays.GetEndTriangle(static_cast<int32_t>(mesh));
  float* base = this->Values.data() + this->Layouts[mesh].Offset;
  const size_t stride = static_cast<size_t>(this->Stride);
  std::vector<unsigned char> back(static_cast<size_t>(last - first));
  vtkSMPTools::For(first, last,
    [&](vtkIdType t0, vtkIdType t1)
    {
      for (vtkIdType t = t0; t < t1; ++t)
      {
        back[t - first] = rays.FacesAway(static_cast<int32_t>(t), eye) ? 1 : 0;
      }
    });
  std::vector<int32_t> missing;
  for (int32_t t = first; t < last; ++t)
  {
    if (!table || !table->Known[2 * size_t(t) + back[t - first]])
    {
      missing.push_back(t);
    }
  }
  auto slot = [&](int32_t t) -> float*
  {
    return table ? table->Data.data() + (2 * size_t(t) + back[t - first]) * stride
                 : base + (t - first) * stride;
  };
  counters.Rays += TraceInBlocks(rays, 0, static_cast<vtkIdType>(missing.size()),
    [&](VisibilityBatch& batch, vtkIdType i0, vtkIdType i1)
    {
      for (vtkIdType i = i0; i < i1; ++i)
      {
        batch.Add(rays.FaceShadePoint(missing[i], eye), slot(missing[i]));
      }
    });
  counters.CachedPoints += static_cast<long long>(last - first) - missing.size();
  if (!table)
  {
    this->ValuesChanged = this->ValuesChanged || !missing.empty();
    return;
  }
  for (int32_t t : missing)
  {
    table->Known[2 * size_t(t) + back[t - first]] = 1;
  }
  for (int32_t t = first; t < last; ++t)
  {
    this->Put(slot(t), base + (t - first) * stride);
  }
}

//------------------------------------------------------------------------------
// Which sides of mesh `mesh`'s vertices its triangles use this frame (st.Sides; the vertices
// whose sides changed go to `changed`). Each triangle's side facing the eye is computed in
// parallel; with `incremental` (st holds the last frame's) only the triangles that turned
// update their vertices' counts of front- and back-facing triangles, else all are counted.
void vtkBlinnPhongVisibilityStage::UpdateVertexSides(size_t mesh, const glm::dvec3& eye,
  bool incremental, VertexSides& st, std::vector<uint32_t>& changed)
{
  const vtkShadingCore::RayService& rays = *this->Rays;
  const int32_t first = rays.GetFirstTriangle(static_cast<int32_t>(mesh));
  const int32_t last = rays.GetEndTriangle(static_cast<int32_t>(mesh));
  const size_t npts = static_cast<size_t>(this->Traced[mesh].Data->GetNumberOfPoints());
  const vtkShadingCore::ReferenceMesh& m = rays.GetScene().Meshes[mesh];
  std::vector<unsigned char>& away = this->ScratchAway;
  away.resize(static_cast<size_t>(last - first));
  vtkSMPTools::For(first, last,
    [&](vtkIdType t0, vtkIdType t1)
    {
      for (vtkIdType t = t0; t < t1; ++t)
      {
        away[t - first] = rays.FacesAway(static_cast<int32_t>(t), eye) ? 2 : 1;
      }
    });
  changed.clear();
  if (!incremental)
  {
    st.Front.assign(npts, 0);
    st.Back.assign(npts, 0);
    st.Sides.assign(npts, 0);
    st.Some.assign(npts, -1);
    for (int32_t t = 0; t < last - first; ++t)
    {
      const glm::u32vec3& c = m.Triangles[t];
      for (const uint32_t v : { c.x, c.y, c.z })
      {
        st.Some[v] = st.Some[v] < 0 ? t : st.Some[v]; // its first triangle (deterministic)
        ++(away[t] == 2 ? st.Back : st.Front)[v];
      }
    }
    st.Used = 0;
    for (uint32_t v = 0; v < npts; ++v)
    {
      st.Sides[v] = (st.Front[v] ? 1 : 0) | (st.Back[v] ? 2 : 0);
      st.Used += (st.Front[v] ? 1 : 0) + (st.Back[v] ? 1 : 0);
      changed.push_back(v);
    }
    st.Away.swap(away);
    return;
  }
  for (int32_t t = 0; t < last - first; ++t)
  {
    if (away[t] == st.Away[t])
    {
      continue;
    }
    const glm::u32vec3& c = m.Triangles[t];
    for (const uint32_t v : { c.x, c.y, c.z })
    {
      --(away[t] == 2 ? st.Front : st.Back)[v];
      ++(away[t] == 2 ? st.Back : st.Front)[v];
      const unsigned char sides = (st.Front[v] ? 1 : 0) | (st.Back[v] ? 2 : 0);
      if (sides != st.Sides[v])
      {
        st.Used += ((sides & 1) - (st.Sides[v] & 1)) + ((sides >> 1) - (st.Sides[v] >> 1));
        st.Sides[v] = sides;
        changed.push_back(v); // (a vertex may come twice; its values are put twice, the same)
      }
    }
  }
  st.Away.swap(away);
}

//------------------------------------------------------------------------------
// Vertex: only the sides the triangles facing the eye (or away from it) need; a vertex shared by
// front- and back-facing triangles gets both, most get one. Only the (vertex, side) points the
// table does not know are traced; the sides not needed read 1. With the cache, a frame that
// follows one of the same layout touches only the vertices whose sides changed.
void vtkBlinnPhongVisibilityStage::TraceVertices(
  size_t mesh, const glm::dvec3& eye, Table* table, Counters& counters)
{
  const vtkShadingCore::RayService& rays = *this->Rays;
  if (this->VertexState.size() != this->Traced.size())
  {
    this->VertexState.assign(this->Traced.size(), VertexSides());
  }
  VertexSides& st = this->VertexState[mesh];
  const PropLayout& layout = this->Layouts[mesh];
  // The buffer and the table hold what this state put there last frame.
  const bool incremental = table && st.Frame + 1 == this->Frames && st.Table == table &&
    st.TableStamp == table->Stamp && st.Offset == layout.Offset &&
    st.ValuesSize == this->Values.size();
  std::vector<uint32_t>& changed = this->ScratchChanged;
  this->UpdateVertexSides(mesh, eye, incremental, st, changed);
  st.Frame = this->Frames;
  st.Table = table;
  st.TableStamp = table ? table->Stamp : 0;
  st.Offset = layout.Offset;
  st.ValuesSize = this->Values.size();
  const vtkShadingCore::ReferenceMesh& m = rays.GetScene().Meshes[mesh];
  float* base = this->Values.data() + layout.Offset;
  const size_t stride = static_cast<size_t>(this->Stride);
  const size_t tableBase = 2 * this->VertexBase[mesh];
  std::vector<size_t> missing; // 2 v + side
  for (const uint32_t v : changed)
  {
    for (size_t p = 2 * size_t(v); p < 2 * size_t(v) + 2; ++p)
    {
      if ((st.Sides[v] & (1 << (p % 2))) && (!table || !table->Known[tableBase + p]))
      {
        missing.push_back(p);
        if (table)
        {
          table->Known[tableBase + p] = 1; // (a vertex listed twice is traced once)
        }
      }
    }
  }
  auto slot = [&](size_t p) -> float*
  { return table ? table->Data.data() + (tableBase + p) * stride : base + p * stride; };
  counters.Rays += TraceInBlocks(rays, 0, static_cast<vtkIdType>(missing.size()),
    [&](VisibilityBatch& batch, vtkIdType i0, vtkIdType i1)
    {
      for (vtkIdType i = i0; i < i1; ++i)
      {
        const size_t p = missing[i], v = p / 2;
        const glm::dvec3 fallback = vtkShadingCore::FaceNormal(m, m.Triangles[st.Some[v]]);
        batch.Add(rays.VertexShadePoint(
                    static_cast<int32_t>(mesh), static_cast<uint32_t>(v), p % 2 == 1, fallback),
          slot(p));
      }
    });
  const std::vector<float> ones(stride, 1.0f);
  for (const uint32_t v : changed)
  {
    for (size_t p = 2 * size_t(v); p < 2 * size_t(v) + 2; ++p)
    {
      const bool used = (st.Sides[v] & (1 << (p % 2))) != 0;
      if (table || !used)
      {
        this->Put(used ? slot(p) : ones.data(), base + p * stride);
      }
    }
  }
  counters.CachedPoints += st.Used - static_cast<long long>(missing.size());
  this->ValuesChanged = this->ValuesChanged || (!table && !missing.empty());
}

//------------------------------------------------------------------------------
// Uploads the frame's values (UploadData) as a float buffer texture that every rewritten stage
// can texelFetch; values the texture already holds are not uploaded again.
bool vtkBlinnPhongVisibilityStage::Upload(vtkRenderer* ren, long long limit, vtkObject* owner)
{
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!win || !this->UploadData ||
    !this->Texture.Upload(win, *this->UploadData, this->UploadStamp, limit, "The visibility buffer",
      "shadows and ambient occlusion are off this frame.", owner))
  {
    return false;
  }
  this->Texture.Activate();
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
  const void* key = PropKey(prop, false);
  program->SetUniformi("bpVisStride", std::max(1, this->Stride));
  program->SetUniform2i("bpVisViewportOrigin", this->Viewport);
  program->SetUniform2i("bpVisViewportSize", this->Viewport + 2);
  vtkCompositeMapperHelper2* helper = vtkBlinnPhongCompositeLayout::AsHelper(mapper);
  if (helper && layout != Layout::Pixel && this->Composite.Has(key))
  {
    // A composite's blocks (its program counts primitives with VTK's PrimitiveIDOffset).
    vtkBlinnPhongCompositeLayout::Source source;
    source.Values = &this->Values;
    source.Stamp = this->ValuesStamp;
    source.Stride = std::max(1, this->Stride);
    source.Unit = this->Texture.GetTextureUnit();
    int unit = -1, offset = -1;
    const bool located = this->Texture.IsActive() &&
      this->Composite.Locate(helper, key, layout == Layout::Vertex, source,
        this->Texture.GetContext(), unit, offset, owner);
    program->SetUniformi("bpVisOffset", located ? offset : -1);
    if ((located ? unit : source.Unit) >= 0)
    {
      program->SetUniformi("bpVisibility", located ? unit : source.Unit);
    }
    program->SetUniformi("bpVisPrimitiveOffset", 0);
    return;
  }
  auto it = this->ByProp.find(key);
  const bool found =
    this->Texture.IsActive() && it != this->ByProp.end() && it->second.Kind == layout;
  program->SetUniformi("bpVisOffset", found ? it->second.Offset : -1);
  if (this->Texture.IsActive())
  {
    program->SetUniformi("bpVisibility", this->Texture.GetTextureUnit());
  }
  int primitiveOffset = 0;
  vtkOpenGLPolyDataMapper* pdm = vtkOpenGLPolyDataMapper::SafeDownCast(mapper);
  if (found && layout == Layout::Triangle && pdm && vtkBlinnPhongMapperAccess::IsStrips(pdm, vao))
  {
    primitiveOffset = it->second.StripOffset;
  }
  program->SetUniformi("bpVisPrimitiveOffset", primitiveOffset);
}

//------------------------------------------------------------------------------
void vtkBlinnPhongVisibilityStage::EndFrame()
{
  this->Composite.EndFrame();
  this->Texture.Deactivate();
}

//------------------------------------------------------------------------------
void vtkBlinnPhongVisibilityStage::ReleaseCache()
{
  this->Cache.Clear();
  this->VertexState.clear();
  this->Texture.Forget();
  if (this->Rays)
  {
    this->Rays->ReleaseShadowCulling();
  }
}

//------------------------------------------------------------------------------
void vtkBlinnPhongVisibilityStage::ReleaseGraphicsResources(vtkWindow* w)
{
  this->ReleaseCache();
  // The Embree device and scene go with the GL objects (the next frame rebuilds them).
  this->Rays.reset();
  this->Traced.clear();
  this->Composite.ReleaseGraphicsResources(w);
  this->Texture.ReleaseGraphicsResources(w);
  this->Raster.ReleaseGraphicsResources(w);
  this->PixelIds = std::vector<uint32_t>();
}
