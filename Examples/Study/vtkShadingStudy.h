// SPDX-License-Identifier: BSD-3-Clause
// Shared declarations of vtkshading-study's parts (normals, shading, outputs).
#ifndef vtkShadingStudy_h
#define vtkShadingStudy_h

#include "vtkShadingTiming.h" // Examples/Common: NowMs, MedianMs, CPUModel

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace vtkShadingStudy
{
using vtkShadingExamples::MedianMs;
using vtkShadingExamples::NowMs;

/// The study's images (GPU frames, CPU reference and truth) are kImageSize x kImageSize.
constexpr int kImageSize = 256;

enum class StudyMode
{
  Smoke, ///< the smallest levels (the CTest smoke run)
  Quick, ///< the default: under five minutes on a 2-core machine
  Full   ///< adds the finest levels
};

/// The shipped bunny (source tree, else the installed copy).
inline std::string BunnyPath()
{
  std::string bunny = VTKSHADING_DATA_DIR "/bunny.ply";
  std::ifstream probe(bunny);
  if (!probe)
  {
    bunny = VTKSHADING_INSTALLED_DATA_DIR "/bunny.ply";
  }
  return bunny;
}

/// `v` formatted by the printf format `f` (one number).
inline std::string Fmt(const char* f, double v)
{
  char b[64];
  std::snprintf(b, sizeof(b), f, v);
  return b;
}

/// Part 1: writes normals_accuracy.md/csv into `out`; returns the Markdown.
std::string RunNormalsStudy(const std::string& out, StudyMode mode);

/// One configuration of the shading study (one row of results.csv).
struct Row
{
  std::string Surface;
  std::string Renderer;          ///< gpu-pass or cpu-reference
  std::string Frequency;         ///< face, vertex, fragment
  std::string Weighting;         ///< uniform, area, angle, max; "face" for Face frequency
  std::string Precision;         ///< float (GPU pass), double (CPU reference), double-points
  std::string Readback = "none"; ///< float32, uint8 (GPU pass), float64 (CPU reference)
  long long Triangles = 0;
  std::string Effects = "none"; ///< none, shadows, shadows+ao, ao (the AO sweep)
  int AOSamples = 0;            ///< AO rays per shading point (0: no AO)
  long long Rays = 0;           ///< GPU pass: rays of the last frame (all kinds); CPU: 0
  long long AORays = 0;         ///< GPU pass: AO rays of the last frame
  std::string Reference;        ///< what the error is measured against
  double RMSE = 0, Max = 0, InteriorRMSE = 0, InteriorMax = 0, SilhouetteRMSE = 0,
         SilhouetteMax = 0;
  long InteriorPixels = 0, SilhouettePixels = 0;
  double NormalsMs = 0, BVHMs = 0, RaysMs = 0, DrawMs = 0, FirstFrameMs = 0;
  double TotalMs() const { return this->NormalsMs + this->BVHMs + this->RaysMs + this->DrawMs; }
  /// One frame with the geometry in place: the rays and the draw.
  double FrameMs() const { return this->RaysMs + this->DrawMs; }
};

} // namespace vtkShadingStudy

#endif
