// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongPass
 * @brief   Replaces the lighting of lit polygonal surfaces by the Blinn-Phong model of
 *          vtkBlinnPhongCore.h, evaluated per face, per vertex or per fragment.
 *
 * vtkBlinnPhongPass is a vtkOpenGLRenderPass that renders its delegate pass with itself
 * registered on every prop (vtkOpenGLRenderPass::RenderPasses()), so that every
 * vtkOpenGLPolyDataMapper / vtkCompositePolyDataMapper2 calls its shader hooks:
 *
 * @code
 * vtkNew<vtkBlinnPhongPass> pass;
 * pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
 * renderer->SetPass(pass);
 * @endcode
 *
 * Per colour channel it evaluates (the GLSL is the twin of vtkShadingCore::BlinnPhong)
 *
 *   L = ka Ia + sum_lights [ kd (I atten) max(0, n.l) + ks (I atten) max(0, n.h)^p ]
 *
 * with ka, kd, ks = Ambient x AmbientColor, Diffuse x DiffuseColor, Specular x SpecularColor of
 * the vtkProperty (or of the scalar colours), p its SpecularPower (or the actor's
 * SPECULAR_POWER() key, which is not limited to vtkProperty's [0, 128]), Ia the renderer's
 * ambient (vtkRenderer::GetAmbient, which stock VTK ignores) and I a light's Intensity times its
 * DiffuseColor (diffuse term) or SpecularColor (specular term). Positional lights fall off as
 * 1/max(r^2, MinimumDistance^2) (default, SetFalloffToInverseSquare) or with VTK's attenuation
 * 1/(c0 + c1 r + c2 r^2) (SetFalloffToVTKAttenuation); directional lights and the headlight do not
 * fall off; spot lights (positional, cone angle < 90) as VTK. The displayed colour is clamped to
 * [0, 1]; no NaN or Inf reaches a pixel.
 *
 * Frequencies:
 * - Face (flat): a geometry shader computes each triangle's centroid and face normal
 *   normalize(cross(p1 - p0, p2 - p0)) in view coordinates, flipped to face the eye, evaluates
 *   the model once and passes the result flat to all three vertices: every triangle is one
 *   colour. Per-vertex scalar colours are averaged over the triangle.
 * - Vertex (Gouraud): the model is evaluated in the vertex shader with the vertex normal, for the
 *   front side (n) and the back side (-n); the results are interpolated. With per-vertex scalar
 *   colours, the diffuse term is premultiplied by the vertex colour in the vertex shader (true
 *   Gouraud). A mesh without point normals is shaded per vertex with the face normal (in the
 *   geometry shader).
 * - Fragment (Phong, default): the mapper's interpolated normal and position, model per
 *   fragment; a zero-length interpolated normal falls back to the face normal from dFdx/dFdy.
 *
 * Shadows and ambient occlusion (Embree, on the CPU; the GPU reads the result):
 * - shadows when the renderer asks (vtkRenderer::SetUseShadows(true), VTK's and OSPRay's
 *   convention): each light's diffuse and specular terms times 1 - a (1 - visible), with a the
 *   light's vtkLight::ShadowAttenuation (default 1; 0 opts the light out: no rays);
 * - ambient occlusion with SetAmbientOcclusionSamples(n > 0): ka Ia times the unoccluded
 *   fraction of n cosine-weighted hemisphere rays;
 * - both at the shading frequency, with the CPU reference renderer's code
 *   (vtkShadingCore::ReferenceRenderer): Face once per triangle at its centroid, Vertex once per
 *   vertex and side (n, -n) then interpolated, Fragment once per pixel (the point where the
 *   pixel centre's ray meets the triangle the rasterizer drew there; see
 *   SetRasterShadingPoints). The values go to the shaders as a float buffer texture.
 * - the Embree scene holds every visible lit surface actor whose input is a vtkPolyData (its
 *   actor matrix applied, re-centred in double before the float BVH) and is rebuilt only when an
 *   actor, its data (MTime), its matrix, its visibility or its opacity changes; the visibility
 *   values are kept across frames (see SetUseVisibilityCache).
 *   The poly-data blocks of a composite data set (vtkCompositePolyDataMapper2) are traced like
 *   separate actors: they cast and receive shadows and AO at every frequency (at Face and
 *   Vertex each block's values are found in the numbering of the helper that draws it).
 *   SetOccluders() adds surfaces that only occlude.
 * - translucent occluders transmit: a shadow or AO ray that crosses surfaces of opacities a1,
 *   a2, ... carries prod(1 - ai) of the light (each crossing counts: a closed translucent box
 *   passes (1 - a)^2; opacity 1 blocks), with an Embree occlusion filter on the translucent
 *   meshes only; the shader variant key then ends in " transmission".
 * - ray origins are offset by a floating-point error bound (pbrt-style), not an epsilon; a point
 *   whose ray would not be finite is unshadowed and counted (GetNumberOfSkippedRaysLastFrame).
 *
 * Simulate only what the scene calls for: each render derives a plan from the scene (which lights
 * are on and positional or spots, whether any lit prop has ka > 0 with a non-zero renderer
 * ambient, ks > 0 with a specular light, whether shadows or AO are asked for and possible). No
 * shadows and no AO: no Embree device, no BVH, no rays. The shaders are compiled with only the
 * plan's terms (no specular code when ks = 0 everywhere, no falloff code without a positional
 * light, no ambient term without ambient, the light loop unrolled to the number of lights);
 * GetShaderVariantKey() names them, GetNumberOfBVHBuilds() and GetNumberOfRaysLastFrame() count
 * the ray work.
 *
 * Translucent props: with vtkRenderer::SetUseDepthPeeling(1) they render order-independently as in
 * stock VTK (the delegate vtkRenderStepsPass's translucent step goes through a
 * vtkDepthPeelingPass, with the renderer's MaximumNumberOfPeels and OcclusionRatio).
 *
 * Props the mapper does not light (Lighting off, points and lines without normals, 2D actors,
 * text), PBR materials, selection renders and vtkLightingMapPass renders are left unchanged.
 * Lit points and lines (with normals) are shaded per fragment whatever the frequency.
 *
 * Shader caching: the frequency and the plan's variant are part of the generated source, and
 * GetShaderStageMTime() changes when either does, so mappers rebuild their source and VTK's shader
 * cache (keyed on the source's MD5) returns the program compiled before for that variant. The pass
 * memoizes its own rewrites (keyed on the incoming sources and the variant);
 * GetNumberOfShaderBuilds() counts the rewrites it actually performed, so switching back to a
 * frequency used before does not increase it.
 *
 * The shading model lives in the VTK-free header vtkBlinnPhongCore.h; the GLSL in
 * glsl/vtkBlinnPhongModel.glsl (its one twin); the stages of a frame are in their own files
 * (ARCHITECTURE.md).
 */
#ifndef vtkBlinnPhongPass_h
#define vtkBlinnPhongPass_h

#include "vtkOpenGLRenderPass.h"
#include "vtkShadingEnums.h"           // for the frequency and falloff values
#include "vtkShadingRenderingModule.h" // for export macro

#include <memory> // for std::unique_ptr

class vtkActor;
class vtkInformationDoubleKey;
class vtkPolyData;
class vtkRenderer;

class VTKSHADINGRENDERING_EXPORT vtkBlinnPhongPass : public vtkOpenGLRenderPass
{
public:
  static vtkBlinnPhongPass* New();
  vtkTypeMacro(vtkBlinnPhongPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The shading frequencies (vtkShadingCore::ShadingFrequency's values).
  enum FrequencyType
  {
    FACE = vtkShadingCore::FaceValue,
    VERTEX = vtkShadingCore::VertexValue,
    FRAGMENT = vtkShadingCore::FragmentValue
  };

  /// The falloff laws of positional lights (vtkShadingCore::Falloff's values).
  enum FalloffType
  {
    /// 1 / max(r^2, MinimumDistance^2)
    INVERSE_SQUARE = vtkShadingCore::InverseSquareValue,
    /// 1 / (c0 + c1 r + c2 r^2), vtkLight::GetAttenuationValues()
    VTK_ATTENUATION = vtkShadingCore::VTKAttenuationValue
  };

  /// Maximum number of lights (switched on) that are evaluated; further lights are ignored.
  static constexpr int MaximumNumberOfLights = 16;

  ///@{
  /**
   * Shading frequency. Default FRAGMENT. Values out of range are rejected with an error.
   */
  void SetFrequency(int frequency);
  vtkGetMacro(Frequency, int);
  void SetFrequencyToFace() { this->SetFrequency(FACE); }
  void SetFrequencyToVertex() { this->SetFrequency(VERTEX); }
  void SetFrequencyToFragment() { this->SetFrequency(FRAGMENT); }
  const char* GetFrequencyAsString();
  static const char* GetFrequencyAsString(int frequency);
  ///@}

  ///@{
  /**
   * Falloff of positional lights. Default INVERSE_SQUARE. Values out of range are rejected.
   */
  void SetFalloff(int falloff);
  vtkGetMacro(Falloff, int);
  void SetFalloffToInverseSquare() { this->SetFalloff(INVERSE_SQUARE); }
  void SetFalloffToVTKAttenuation() { this->SetFalloff(VTK_ATTENUATION); }
  const char* GetFalloffAsString();
  ///@}

  ///@{
  /**
   * Distance below which r^2 is clamped in the inverse-square falloff (scene units). Must be
   * positive and finite; default 1e-6.
   */
  void SetMinimumDistance(double d);
  vtkGetMacro(MinimumDistance, double);
  ///@}

  ///@{
  /**
   * Ambient occlusion: the ambient term ka Ia times the unoccluded fraction of
   * `AmbientOcclusionSamples` cosine-weighted hemisphere rays (a deterministic low-discrepancy
   * set, so images are reproducible) of length `AmbientOcclusionDistance` (<= 0, the default: a
   * tenth of the traced scene's bounding-box diagonal), evaluated at the shading frequency.
   * 0 samples (the default) is off. Negative counts and non-finite distances are rejected.
   */
  void SetAmbientOcclusionSamples(int n);
  vtkGetMacro(AmbientOcclusionSamples, int);
  void SetAmbientOcclusionDistance(double d);
  vtkGetMacro(AmbientOcclusionDistance, double);
  ///@}

  ///@{
  /**
   * What the pass simulated (the per-frame plan; see the class description):
   * - NumberOfBVHBuilds: Embree scenes built since the pass was created;
   * - NumberOfRaysLastFrame: rays cast in the last render (primary + shadow + AO), and each kind,
   *   and the rays not cast because they were not finite (such points count as unshadowed);
   * - LastBVHBuildTime, LastRayTime: seconds spent building (0 when nothing was rebuilt) and
   *   tracing in the last render.
   */
  vtkGetMacro(NumberOfBVHBuilds, vtkIdType);
  vtkGetMacro(NumberOfRaysLastFrame, vtkIdType);
  vtkGetMacro(NumberOfPrimaryRaysLastFrame, vtkIdType);
  vtkGetMacro(NumberOfShadowRaysLastFrame, vtkIdType);
  vtkGetMacro(NumberOfAmbientOcclusionRaysLastFrame, vtkIdType);
  vtkGetMacro(NumberOfSkippedRaysLastFrame, vtkIdType);
  vtkGetMacro(LastBVHBuildTime, double);
  vtkGetMacro(LastRayTime, double);
  ///@}

  ///@{
  /**
   * The visibility cache (on by default): shadow and AO values are kept across frames, keyed by
   * what they depend on: the traced geometry (actors, their data and matrices, which are
   * visible), the occluders' opacities, the lights' geometry (position or direction, spot cone,
   * ShadowAttenuation), the AO settings and, at Fragment, the camera and viewport. Face and
   * Vertex keep each (triangle or vertex, side) value and trace only the points a frame needs
   * that were not evaluated yet (a moving camera traces only the sides that newly face it);
   * Fragment re-traces after a camera change. Anything else (colours, kd, ks, p, ambient values,
   * light intensities, a frequency used before) casts no ray.
   * NumberOfCachedShadingPointsLastFrame counts the points whose values were reused (the ray
   * counters count only rays actually cast).
   *
   * The cache holds at most MaximumCacheMemory bytes (default 256 MiB; tables the frame does not
   * use are dropped first, and a frame whose values do not fit is traced without the cache);
   * GetCacheMemory() is what it holds. It is freed by ReleaseGraphicsResources(), when the traced
   * geometry changes, and when the scene's geometry goes away.
   */
  vtkSetMacro(UseVisibilityCache, vtkTypeBool);
  vtkGetMacro(UseVisibilityCache, vtkTypeBool);
  vtkBooleanMacro(UseVisibilityCache, vtkTypeBool);
  void SetMaximumCacheMemory(vtkIdType bytes);
  vtkGetMacro(MaximumCacheMemory, vtkIdType);
  vtkIdType GetCacheMemory();
  vtkGetMacro(NumberOfCachedShadingPointsLastFrame, vtkIdType);
  ///@}

  ///@{
  /**
   * An upper bound on the number of values of the visibility buffer (a buffer texture), on top
   * of OpenGL's GL_MAX_TEXTURE_BUFFER_SIZE (0, the default: that limit alone). A frame whose
   * buffer is larger gets an error and is rendered without shadows and ambient occlusion.
   * Lowering it is how the tests exercise that fallback. Negative values are rejected.
   */
  void SetMaximumVisibilityBufferSize(vtkIdType values);
  vtkGetMacro(MaximumVisibilityBufferSize, vtkIdType);
  ///@}

  ///@{
  /**
   * Fragment shading points from the rasterizer (on by default): instead of one CPU primary ray
   * per pixel, the traced meshes are drawn once more into an offscreen target that records, per
   * pixel, the triangle at its centre, and the target is read back; each pixel's point is then
   * rebuilt exactly on that triangle in double (where the pixel's ray meets it), so its error
   * bound and ray offsets are those of a traced hit. Translucent meshes' own pixel layers keep
   * their primary rays. Off, or when the GPU cannot draw the target, every layer is traced.
   * NumberOfRasterizedShadingPointsLastFrame counts the points the rasterizer found (they cast no
   * primary ray). That offscreen draw skips the back faces of closed meshes that are coherently
   * oriented and star-shaped around a point inside them (a sphere, a box, a convex body), seen
   * by a perspective camera from outside their box: no ray from the eye reaches them first, so
   * the recorded triangles are the same (tested); NumberOfHiddenBackFacesLastFrame counts them.
   */
  vtkSetMacro(RasterShadingPoints, vtkTypeBool);
  vtkGetMacro(RasterShadingPoints, vtkTypeBool);
  vtkBooleanMacro(RasterShadingPoints, vtkTypeBool);
  vtkGetMacro(NumberOfRasterizedShadingPointsLastFrame, vtkIdType);
  vtkGetMacro(NumberOfHiddenBackFacesLastFrame, vtkIdType);
  ///@}

  ///@{
  /**
   * Hidden back faces skipped in the raster draws (on by default). A closed mesh that is
   * coherently oriented and star-shaped around a point inside it (a sphere, a box, a convex
   * body), seen by a perspective camera from outside its box, hides each of its triangles that
   * faces away from the eye behind one that faces it: the depth test would reject them. Its
   * stock vtkOpenGLPolyDataMapper then draws only the others (skipped are those facing away by
   * more than 1e-3 of their distance all of whose neighbours do too; nearly edge-on ones and the
   * ring at the silhouette stay), so the rasterizer sets up and shades about half the triangles,
   * and the images do not change (tested pixel for pixel at every frequency). The mapper's index
   * buffer gets its own indices back after each frame. The analysis (closedness, orientation, star
   * shape) runs once per mapper build, from the second frame that draws it, and the selection only
   * when the eye moves relative to the mesh. Where triangles are read by gl_PrimitiveID (Face
   * with rays, cell colours or normals) the skipped ones are drawn degenerate instead. Opaque
   * actors drawn as surfaces only; not with clipping planes, front-face culling, parallel,
   * off-axis or stereo cameras, or a hardware selector. NumberOfSkippedBackFacesLastFrame counts
   * the triangles not drawn; NumberOfBackFaceAnalyses the analyses.
   */
  vtkSetMacro(SkipHiddenBackFaces, vtkTypeBool);
  vtkGetMacro(SkipHiddenBackFaces, vtkTypeBool);
  vtkBooleanMacro(SkipHiddenBackFaces, vtkTypeBool);
  vtkGetMacro(NumberOfSkippedBackFacesLastFrame, vtkIdType);
  vtkGetMacro(NumberOfBackFaceAnalyses, vtkIdType);
  ///@}

  ///@{
  /**
   * Shadow culling (on by default): for each triangle and each light that casts shadows, a
   * conservative test on the CPU (a separating axis between every other triangle and the volume
   * the triangle's shadow rays sweep towards the light, with margins above any ray offset and
   * float rounding) proves, where it can, that no ray from that triangle to that light can be
   * blocked. Those rays are not cast (their visibility is exactly the 1 they would have found)
   * and, at Fragment without AO, a pixel on a triangle every such light reaches needs no shading
   * point at all. The classification depends only on the geometry and the lights' positions,
   * directions and shadow casting: a camera orbit keeps it (NumberOfShadowCullings counts the
   * classifications, LastShadowCullingTime is the last one's seconds, 0 when kept).
   * Conversely, where every ray from a cell of a triangle towards a light must cross an opaque
   * closed mesh (it meets a ball proved inside that mesh), the rays are not cast either: their
   * value is the blocked one they would have found (an umbra).
   * NumberOfCulledShadowRaysLastFrame counts all the rays not cast, of which
   * NumberOfUmbraShadowRaysLastFrame those proved blocked; NumberOfShadowRaysLastFrame still
   * counts only rays actually cast. Images are identical with it on or off (tested).
   */
  vtkSetMacro(ShadowCulling, vtkTypeBool);
  vtkGetMacro(ShadowCulling, vtkTypeBool);
  vtkBooleanMacro(ShadowCulling, vtkTypeBool);
  vtkGetMacro(NumberOfShadowCullings, vtkIdType);
  vtkGetMacro(LastShadowCullingTime, double);
  vtkGetMacro(NumberOfCulledShadowRaysLastFrame, vtkIdType);
  vtkGetMacro(NumberOfUmbraShadowRaysLastFrame, vtkIdType);
  ///@}

  ///@{
  /**
   * A budget of compiled shader programs of this pass's rewrites (default 64; it must be >= 1).
   * Every scene plan is a shader variant, and VTK's shader cache keeps every program it compiled
   * until the window's ReleaseGraphicsResources (about 0.4 MB each on llvmpipe): after each
   * frame the compiled programs beyond the budget that the frame did not use give back their GL
   * program, least recently used first, and VTK compiles one again when it is next used.
   * GetNumberOfShaderProgramsReleased() counts them.
   */
  void SetMaximumShaderPrograms(int programs);
  vtkGetMacro(MaximumShaderPrograms, int);
  vtkIdType GetNumberOfShaderProgramsReleased();
  ///@}

  ///@{
  /**
   * Occluders: surfaces in world coordinates (points, polygons and strips) that cast shadows and
   * occlude ambient-occlusion rays but are not drawn by this renderer, e.g. the surfaces the other
   * ranks of a distributed render draw (vtkShadingSurfaces::Collect gives a renderer's). Their
   * MTime is part of the scene's: a new or modified set rebuilds the BVH. Default none.
   */
  void SetOccluders(vtkPolyData* occluders);
  vtkPolyData* GetOccluders();
  ///@}

  /**
   * A readable key of the shader variant of the last render: the frequency, the number of
   * lights and the terms compiled in (ambient, diffuse, specular, falloff=..., spot, shadows,
   * ao), e.g. "Fragment lights=2 diffuse specular falloff=1/r^2 shadows". Empty before the first
   * render.
   */
  const char* GetShaderVariantKey();

  /**
   * Number of times this pass rewrote a shader program's source (a memoized rewrite, e.g. when a
   * frequency used before is selected again, does not count).
   */
  vtkIdType GetNumberOfShaderBuilds();

  /**
   * Actor key (in vtkActor::GetPropertyKeys()): a specular power p >= 0 that replaces the
   * vtkProperty's SpecularPower (which VTK clamps to [0, 128]). Use SetActorSpecularPower().
   * It is vtkShadingActorKeys::SPECULAR_POWER().
   */
  static vtkInformationDoubleKey* SPECULAR_POWER();

  ///@{
  /**
   * Set (validated: p must be >= 0 and finite, else an error and no change) or remove the
   * SPECULAR_POWER() key of an actor.
   */
  static bool SetActorSpecularPower(vtkActor* actor, double p);
  static void RemoveActorSpecularPower(vtkActor* actor);
  ///@}

  ///@{
  /**
   * The pass that renders the scene (typically a vtkRenderStepsPass). Required.
   */
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  virtual void SetDelegatePass(vtkRenderPass* delegatePass);
  ///@}

  /**
   * Render the delegate with this pass registered on the props.
   */
  void Render(const vtkRenderState* s) override;

  void ReleaseGraphicsResources(vtkWindow* w) override;

  ///@{
  /**
   * vtkOpenGLRenderPass API (called by the mappers).
   */
  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override;
  ///@}

protected:
  vtkBlinnPhongPass();
  ~vtkBlinnPhongPass() override;

  vtkRenderPass* DelegatePass = nullptr;
  int Frequency = FRAGMENT;
  int Falloff = INVERSE_SQUARE;
  double MinimumDistance = 1e-6;
  vtkTimeStamp ShaderStageTime;
  int AmbientOcclusionSamples = 0;
  double AmbientOcclusionDistance = 0.0;
  vtkIdType NumberOfBVHBuilds = 0;
  vtkIdType NumberOfRaysLastFrame = 0;
  vtkIdType NumberOfPrimaryRaysLastFrame = 0;
  vtkIdType NumberOfShadowRaysLastFrame = 0;
  vtkIdType NumberOfAmbientOcclusionRaysLastFrame = 0;
  vtkIdType NumberOfSkippedRaysLastFrame = 0;
  double LastBVHBuildTime = 0.0;
  double LastRayTime = 0.0;
  vtkTypeBool UseVisibilityCache = 1;
  vtkIdType MaximumCacheMemory = vtkIdType(256) << 20;
  vtkIdType MaximumVisibilityBufferSize = 0;
  int MaximumShaderPrograms = 64;
  vtkIdType NumberOfCachedShadingPointsLastFrame = 0;
  vtkTypeBool RasterShadingPoints = 1;
  vtkIdType NumberOfRasterizedShadingPointsLastFrame = 0;
  vtkTypeBool ShadowCulling = 1;
  vtkIdType NumberOfShadowCullings = 0;
  double LastShadowCullingTime = 0.0;
  vtkIdType NumberOfCulledShadowRaysLastFrame = 0;
  vtkIdType NumberOfHiddenBackFacesLastFrame = 0;
  vtkIdType NumberOfUmbraShadowRaysLastFrame = 0;
  vtkTypeBool SkipHiddenBackFaces = 1;
  vtkIdType NumberOfSkippedBackFacesLastFrame = 0;
  vtkIdType NumberOfBackFaceAnalyses = 0;

private:
  vtkBlinnPhongPass(const vtkBlinnPhongPass&) = delete;
  void operator=(const vtkBlinnPhongPass&) = delete;

  void PlanFrame(vtkRenderer* ren);
  void ConfigureDepthPeeling(vtkRenderer* ren);
  void TraceVisibility(vtkRenderer* ren);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
