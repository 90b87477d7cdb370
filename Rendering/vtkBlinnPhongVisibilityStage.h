// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongVisibilityStage
 * @brief   Stage 4 of a vtkBlinnPhongPass frame (only when the scene plan casts rays): shadow and
 *          ambient-occlusion visibility at the shading frequency, from the ray service, uploaded
 *          for the shaders.
 *
 * - The ray service's scene holds the visible, lit, surface-represented poly-data actors (the
 *   scene reader's Meshes); it is rebuilt only when an actor, its data's MTime, its matrix or
 *   its visibility changes. Embree's errors become the pass's vtkErrorMacro.
 * - Shading points at the frequency, laid out per prop in one float buffer: Face, one per
 *   triangle centroid; Vertex, two per vertex (n and -n, only the sides some triangle uses);
 *   Fragment, one per pixel of the viewport: the triangle the rasterizer puts at each pixel
 *   centre (vtkBlinnPhongPixelTriangles, a GPU read-back) with the point rebuilt exactly on it,
 *   or, without that (Options::RasterPoints off, or the GPU cannot), batched primary rays
 *   through the pixel centres (the inverse composite projection, so any camera works). With
 *   translucent meshes, that layer skips them (an opaque surface seen through a translucent one
 *   gets its own visibility), and each translucent mesh has a pixel layer of its own whose
 *   primary rays hit only it (per pixel, its nearest surface: the back faces of a closed
 *   translucent surface use the visibility of its front faces).
 * - Shadow culling (Options::CullShadows): the ray service classifies which (triangle, light)
 *   pairs, and cells of large triangles, no shadow ray can be blocked (in parallel, when the
 *   geometry or the lights' geometry changed, for Face and Fragment frames); their rays are not
 *   cast, and Fragment pixels on a shadow-free triangle or cell get no point.
 * - Traced in blocks of 256 points per thread (vtkSMPTools), uploaded as a buffer texture that
 *   every rewritten stage texelFetches; its size is checked against GL_MAX_TEXTURE_BUFFER_SIZE.
 *
 * Private to the pass (not installed).
 */
#ifndef vtkBlinnPhongVisibilityStage_h
#define vtkBlinnPhongVisibilityStage_h

#include "vtkBlinnPhongCompositeLayout.h"
#include "vtkBlinnPhongPixelTriangles.h"
#include "vtkBlinnPhongScenePlan.h"
#include "vtkBlinnPhongVisibilityCache.h"
#include "vtkBlinnPhongVisibilityTexture.h"
#include "vtkShadingRayService.h"
#include "vtkShadingSceneReader.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <unordered_map>
#include <vector>

class vtkAbstractMapper;
class vtkObject;
class vtkOpenGLVertexArrayObject;
class vtkPolyData;
class vtkProp;
class vtkRenderer;
class vtkShaderProgram;
class vtkWindow;

class vtkBlinnPhongVisibilityStage
{
public:
  vtkBlinnPhongVisibilityStage();
  ~vtkBlinnPhongVisibilityStage();

  /// The frame's lighting and effects as the ray service takes them.
  struct Lighting
  {
    const std::vector<vtkShadingScene::SceneLight>* Lights = nullptr; ///< world coordinates
    glm::dvec3 Ambient{ 0.0 };
    vtkShadingCore::Falloff Falloff = vtkShadingCore::Falloff::InverseSquare;
    double MinimumDistance = 1e-6;
    int AmbientOcclusionSamples = 0;
    double AmbientOcclusionDistance = 0.0;
  };

  /// The pass's settings of the stage.
  struct Options
  {
    bool Cache = true;            ///< keep visibility across frames (vtkBlinnPhongVisibilityCache)
    size_t MaximumCacheBytes = 0; ///< the cache's budget
    long long MaximumBufferValues = 0; ///< > 0: a lower limit than GL_MAX_TEXTURE_BUFFER_SIZE
    bool RasterPoints = true; ///< Fragment: shading points from the rasterizer, not primary rays
    bool CullShadows = true;  ///< cast no shadow ray that shadow culling proves unblocked
  };

  /// What the stage did this frame (the pass's counters).
  struct Counters
  {
    vtkShadingCore::RayCounts Rays;
    long long CachedPoints = 0;    ///< shading points whose values came from the cache
    long long RasterPoints = 0;    ///< Fragment shading points found by the rasterizer
    long long HiddenTriangles = 0; ///< back faces the rasterizer's id pass did not draw
    int BVHBuilds = 0;             ///< 0 or 1
    int ShadowCullings = 0;        ///< 0 or 1: the (triangle, light) pairs were classified anew
    double ShadowCullingTime = 0.0;
    double BVHBuildTime = 0.0;
    double RayTime = 0.0;
  };

  /// Traces this frame's visibility (`owner` reports errors). Without rays it only forgets the
  /// last frame's layouts.
  Counters Trace(vtkRenderer* renderer, const vtkBlinnPhongScenePlan& plan,
    const Lighting& lighting, const Options& options, vtkObject* owner);

  /// Bytes held by the visibility cache; ReleaseCache() frees them.
  size_t GetCacheMemory() const { return this->Cache.GetMemory(); }
  void ReleaseCache();
  /// Bytes held by shadow culling (its hierarchy and classification).
  size_t GetShadowCullingMemory() const
  {
    return this->Rays ? this->Rays->GetShadowCullingMemory() : 0;
  }

  /// Sets the visibility uniforms of a rewritten program that reads them.
  void ApplyUniforms(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* vao, vtkObject* owner);

  /// Surfaces (world coordinates) that occlude but are not drawn here, e.g. other ranks'.
  void SetOccluders(vtkPolyData* occluders);
  vtkPolyData* GetOccluders() const;

  /// After the delegate rendered: the texture unit is given back.
  void EndFrame();
  void ReleaseGraphicsResources(vtkWindow* w);

private:
  // How a prop's shading points are laid out in the visibility buffer.
  enum class Layout
  {
    None,     // not in the ray-traced scene: visible
    Triangle, // one point per triangle (Face; Vertex without point normals)
    Vertex,   // two points per vertex, front (n) and back (-n)
    Pixel     // one point per pixel of the renderer's viewport
  };
  struct PropLayout
  {
    Layout Kind = Layout::None;
    int Offset = 0;      // first value (floats) of the prop in the buffer
    int StripOffset = 0; // triangle index of the first strip triangle (Triangle layout)
  };

  using Table = vtkBlinnPhongVisibilityCache::Table;
  /// The scene's geometry: the actors whose triangles are traced, and their opacities. (The one
  /// place that collects it.)
  static std::vector<vtkShadingScene::SceneMesh> CollectSceneGeometry(
    vtkRenderer* renderer, std::vector<double>& opacities);
  bool UpdateScene(vtkRenderer* renderer, const vtkBlinnPhongScenePlan& plan,
    const Lighting& lighting, Counters& counters, vtkObject* owner);
  void CullShadows(bool enabled, bool needed, Counters& counters);
  size_t LayOut(vtkRenderer* renderer, const vtkBlinnPhongScenePlan& plan);
  void TracePixels(vtkRenderer* renderer, Table* table, bool raster, Counters& counters);
  bool ReusePixels(const Table* table, const std::vector<double>& view, Counters& counters);
  void KeepPixels(Table* table, std::vector<double>&& view, long long points);
  bool RasterLayer(vtkRenderer* renderer, const double worldToClip[16], const glm::dvec3* eye);
  void TraceTriangles(size_t mesh, const glm::dvec3& eye, Table* table, Counters& counters);
  void TraceVertices(size_t mesh, const glm::dvec3& eye, Table* table, Counters& counters);
  void Put(const float* from, float* to);
  bool Upload(vtkRenderer* renderer, long long limit, vtkObject* owner);

  std::unique_ptr<vtkShadingCore::RayService> Rays;
  std::vector<vtkShadingScene::SceneMesh> Traced;
  std::vector<PropLayout> Layouts; // of Traced, this frame
  // Keyed by PropKey(): a prop's property keys, which an actor shares with the device actor that
  // draws for it (ParaView's vtkPVLODActor), else the prop itself.
  std::unordered_map<const void*, PropLayout> ByProp;
  std::vector<float> Values; // the frame's buffer at Face and Vertex, and Fragment without cache
  std::vector<double> Opacities;       // of this frame's meshes
  std::vector<double> TracedOpacities; // of Traced (its occluders transmit 1 - a)
  std::vector<size_t> VertexBase;      // first point of each mesh in the Vertices table
  std::vector<int32_t> PixelLayers;    // Fragment: the opaque meshes, then each translucent one
  vtkBlinnPhongPixelTriangles Raster;  // Fragment: the first layer's triangles per pixel
  std::vector<uint32_t> PixelIds;      // this frame's, when Raster drew them
  unsigned long long SceneStamp = 0;   // counts the ray service's scenes
  vtkBlinnPhongVisibilityCache Cache;
  const std::vector<float>* UploadData = nullptr; // what goes to the GPU this frame, its stamp
  unsigned long long UploadStamp = 0;
  unsigned long long ValuesStamp = 0;
  bool ValuesChanged = false;
  // Per traced mesh, the sides its vertices used at the last Vertex frame (TraceVertices), so
  // that a camera move updates only the vertices whose triangles turned.
  struct VertexSides
  {
    std::vector<unsigned char> Away;   // per triangle: 1 faces the eye, 2 faces away
    std::vector<uint32_t> Front, Back; // per vertex: its triangles facing the eye, and away
    std::vector<unsigned char> Sides;  // per vertex: 1 front used, 2 back used, 3 both
    std::vector<int32_t> Some;         // per vertex: its first triangle (in its mesh)
    long long Used = 0;                // (vertex, side) points used
    unsigned long long Frame = 0;      // Frames when it was last updated
    const void* Table = nullptr;       // the table and buffer layout it was put into
    unsigned long long TableStamp = 0;
    int Offset = -1;
    size_t ValuesSize = 0;
  };
  void UpdateVertexSides(size_t mesh, const glm::dvec3& eye, bool incremental, VertexSides& st,
    std::vector<uint32_t>& changed);
  std::vector<VertexSides> VertexState; // of Traced
  unsigned long long Frames = 0;        // Trace calls
  std::vector<unsigned char> ScratchAway;
  std::vector<uint32_t> ScratchChanged;
  int Stride = 0;
  int Viewport[4] = { 0, 0, 0, 0 };       // x, y, width, height of the traced pixels
  vtkBlinnPhongVisibilityTexture Texture; // the frame's buffer on the GPU
  vtkBlinnPhongCompositeLayout Composite; // where composite blocks are found at Face, Vertex
  vtkSmartPointer<vtkPolyData> Occluders;
  vtkMTimeType TracedOccluders = 0; // the occluders' MTime in the scene (0: none)
};

#endif
