// SPDX-License-Identifier: BSD-3-Clause
/**
 * The two renderers vtkshading-study measures, timed, and the error of their images: the GPU pass
 * (vtkBlinnPhongPass in an offscreen window, rendered into an RGBA32F framebuffer and read back in
 * float, vtkShadingStudyReadback.h) and the CPU reference renderer
 * (Embree, double, with its BVH build and its rays timed apart); the progress line on stderr.
 */
#ifndef vtkShadingStudyMeasure_h
#define vtkShadingStudyMeasure_h

#include "vtkShadingStudy.h"
#include "vtkShadingStudyMetrics.h"
#include "vtkShadingStudyReadback.h"
#include "vtkShadingStudyScenes.h"
#include "vtkShadingStudyTruth.h"

#include "vtkBlinnPhongPass.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace vtkShadingStudy
{

/// An image: RGB in [0, 1] with coverage.
struct Frame
{
  int W = 0, H = 0;
  std::vector<double> RGB;
  std::vector<unsigned char> Coverage;
  std::string Readback = "none"; ///< float32 / uint8 (GPU frames), float64 (CPU reference)
};

/// The times (ms) of one configuration; each renderer sets those it measures.
struct FrameTimes
{
  double DrawMs = 0.0;       ///< GPU: median frame time less the ray stage and the BVH build
  double FirstFrameMs = 0.0; ///< GPU: the untimed warm-up frame
  double BVHMs = 0.0;        ///< the BVH build (GPU: the last one of the current geometry)
  double RaysMs = 0.0;       ///< the rays (GPU: the pass's ray stage, median)
  long long Rays = 0;        ///< GPU: the rays of the last frame (all kinds)
  long long AORays = 0;      ///< GPU: the AO rays of the last frame
};

/// The GPU scene: an offscreen kImageSize x kImageSize window, the pass, one actor per mesh.
class GpuScene
{
public:
  GpuScene();

  /// The scene's camera, lights and ambient light.
  void SetScene(const SceneSpec& s);

  /// One actor per mesh, with the material of the same index.
  void SetMeshes(const std::vector<vtkPolyData*>& meshes, const std::vector<MaterialSpec>& mats);

  /// Shadows (vtkRenderer::UseShadows) and ambient occlusion (samples, 0 = off) of the pass.
  void SetEffects(bool shadows, int aoSamples);

  /// Renders one warm-up frame and `frames` timed ones (Render() and the float read-back of
  /// vtkShadingStudyReadback.h; the window's 8-bit pixels where that fails: Readback says which);
  /// returns the last frame. DrawMs is the median frame time less the pass's ray stage
  /// (RaysMs, its median: the CPU's Embree visibility work) and BVH build (BVHMs: the last
  /// build of the current geometry, which happens in the first frame after it changed).
  /// Coverage: any non-black pixel (the ambient term keeps every surface pixel above 0 and the
  /// background is black).
  Frame Render(int frequency, int frames, FrameTimes& times);

  /// The OpenGL renderer string of the window's context (renders once).
  std::string GLRenderer();

private:
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkBlinnPhongPass> Pass;
  FloatReadback Float;
  double BuildMs = 0.0; // the last BVH build of the pass (ms)
};

/// What the CPU reference renders: the frequency and the effects.
struct ReferenceRun
{
  int Frequency = vtkBlinnPhongPass::FRAGMENT;
  bool Shadows = false;
  int AOSamples = 0; ///< ambient occlusion rays per shading point (0 = off)
};

/**
 * The CPU reference's image of `meshes` (with the materials of `s`) in the scene `s`: the meshes
 * are read as actors by the module's scene reader (vtkShadingScene::Meshes / ReferenceMeshes),
 * as vtkShadingReferenceRenderer does. Sets `times`' BVHMs (ReferenceRenderer::SetScene) and
 * RaysMs (ReferenceRenderer::Render).
 */
Frame RenderReference(const SceneSpec& s, const std::vector<vtkPolyData*>& meshes,
  const ReferenceRun& run, FrameTimes& times);

/// The error of `test` against `truth` (vtkShadingStudyMetrics.h).
ErrorStats Compare(const Frame& truth, const Frame& test);

/// A truth image as a Frame.
Frame FromTruth(const TruthImage& t);

/// Copies the times and ray counts of a frame into a row.
void SetTimes(Row& r, const FrameTimes& t);

/// Copies the error figures into a row.
void SetError(Row& r, const ErrorStats& e);

/// Progress on stderr: configurations done/total and the time left (estimated from the work done,
/// weighted by triangle count).
class Progress
{
public:
  /// Plans `count` configurations of `tris` triangles (`cpu`: on the CPU reference).
  void Plan(long long tris, bool cpu = false, int count = 1);
  /// Starts the clock.
  void Begin();
  /// Counts a configuration and prints the progress line.
  void Done(const Row& r);

private:
  static double Weight(long long tris, bool cpu);
  int Total = 0, Count = 0;
  double TotalWeight = 0, DoneWeight = 0, Start = 0;
};

} // namespace vtkShadingStudy

#endif
