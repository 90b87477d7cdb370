// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongShaderBuilder
 * @brief   Stage 3 of a vtkBlinnPhongPass frame: the mappers' shaders rewritten for the model at
 *          the shading frequency, with only the terms the scene plan keeps.
 *
 * The model's GLSL is glsl/vtkBlinnPhongModel.glsl, the twin of vtkBlinnPhongCore.h line by line
 * (everything in view coordinates, eye at the origin), with the same defined values for the hard
 * cases: where n.l <= 0 a light adds neither diffuse nor specular; l = -v gives no specular term;
 * p = 0 gives a power term of 1 wherever n.l > 0; r^2 is clamped below at MinimumDistance^2; the
 * displayed value is clamped to [0, 1] and a NaN maps to 0. The plan's #defines (BP_SPECULAR,
 * BP_POSITIONAL, BP_SPOT, BP_SHADOWS, BP_AO, the light count) go in front of it, so the code of a
 * term the scene does not need is not in the shader.
 *
 * One function per frequency:
 * - Fragment: the model per fragment with the interpolated normal;
 * - Vertex (with point normals): the model in the vertex shader for both sides, the sums
 *   interpolated (true Gouraud), the side picked with gl_FrontFacing; where the fragment
 *   shader's colours are the property's uniforms, the two sides' unclamped displayed values are
 *   interpolated instead (6 floats instead of 12, PackVertex);
 * - Face of a stock vtkOpenGLPolyDataMapper (no geometry shader of its own) where its triangles
 *   outnumber the viewport's pixels, or where the context has no geometry shaders: the fragment
 *   shader reads its triangle's vertices through gl_PrimitiveID (vtkBlinnPhongFaceBuffers) and
 *   evaluates the model at the centroid with the face normal: one colour per triangle;
 * - Triangles (Face otherwise, and Vertex without point normals): a geometry shader evaluates the
 * model with the face normal, once at the centroid (Face) or at each vertex (Vertex). Where the
 * context has no geometry shaders (OpenGL < 3.2, or SimulateNoGeometryShaders), Face of other
 * mappers and Vertex without point normals are shaded at Fragment frequency instead, with a
 * vtkErrorMacro of the pass.
 *
 * Rewrites are memoized on (configuration, plan, incoming sources). Private to the pass.
 */
#ifndef vtkBlinnPhongShaderBuilder_h
#define vtkBlinnPhongShaderBuilder_h

#include "vtkBlinnPhongScenePlan.h"
#include "vtkType.h"

#include <string>
#include <unordered_map>

class vtkAbstractMapper;
class vtkObject;
class vtkProp;
class vtkRenderer;

class vtkBlinnPhongShaderBuilder
{
public:
  /// The three shader stages' sources.
  struct Sources
  {
    std::string VS, GS, FS;
  };

  /// How one shader program is rewritten (with the plan, the variant key).
  struct Config
  {
    vtkShadingCore::ShadingFrequency Frequency = vtkShadingCore::ShadingFrequency::Fragment;
    bool Triangles = false;
    bool PointNormals = false;
    bool PointScalars = false;
    bool BackfacePower = false; ///< the FS declares specularPowerUniformBF
    bool EdgesGS = false;
    bool FaceBuffers = false; ///< Face read through gl_PrimitiveID (no geometry shader)
    bool Composite = false;   ///< drawn by a composite mapper's helper (blocks per draw call)
    std::string Variant;      ///< the scene plan's key
    std::string Key() const;
  };

  /**
   * vtkOpenGLRenderPass::PreReplaceShaderValues: rewrites the sources of a lit surface drawn by
   * a stock polygonal mapper (others are left as VTK renders them).
   */
  void PreReplace(Sources& s, vtkAbstractMapper* mapper, vtkProp* prop,
    const vtkBlinnPhongScenePlan& plan, vtkRenderer* renderer, vtkObject* owner);
  /// vtkOpenGLRenderPass::PostReplaceShaderValues: the last substitutions of a rewritten build.
  void PostReplace(Sources& s);

  /// Shader programs built with this pass's rewrite (a variant built before does not count).
  vtkIdType GetNumberOfBuilds() const { return this->Builds; }

  /// Test hook: every context is taken to have no geometry shaders (issue 16's fault).
  static void SimulateNoGeometryShaders(bool on);

private:
  bool Accepts(const Sources& s, vtkAbstractMapper* mapper, vtkProp* prop, vtkRenderer* renderer,
    Config& cfg) const;
  static bool GeometryShaders(vtkRenderer* renderer);
  static void RewriteFragment(const Config& cfg, const vtkBlinnPhongScenePlan& plan, Sources& s);
  static void RewriteVertex(const Config& cfg, const vtkBlinnPhongScenePlan& plan, Sources& s);
  static void PackVertex(const vtkBlinnPhongScenePlan& plan, Sources& s);
  static void RewriteFace(const Config& cfg, const vtkBlinnPhongScenePlan& plan, Sources& s);
  static void RewriteTriangles(const Config& cfg, const vtkBlinnPhongScenePlan& plan, Sources& s);
  static void RewriteTrianglesFragment(
    const Config& cfg, const vtkBlinnPhongScenePlan& plan, Sources& s);

  static constexpr size_t MaxCacheEntries = 256;
  std::unordered_map<std::string, Sources> PreCache;
  std::unordered_map<std::string, Sources> PostCache;
  bool Handling = false; // the build between Pre and Post is one this pass rewrites
  bool PendingMiss = false;
  Config Current;
  vtkBlinnPhongScenePlan CurrentPlan;
  vtkIdType Builds = 0;
};

#endif
