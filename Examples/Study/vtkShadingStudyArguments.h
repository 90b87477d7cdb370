// SPDX-License-Identifier: BSD-3-Clause
// vtkshading-study's command line (vtkshading-study [--out DIR] [--full | --smoke]) and what each
// mode measures.
#ifndef vtkShadingStudyArguments_h
#define vtkShadingStudyArguments_h

#include "vtkShadingStudy.h"

#include <string>
#include <vector>

namespace vtkShadingStudy
{

/// The command line.
struct StudyOptions
{
  std::string Out = "shading-study"; ///< the output folder
  StudyMode Mode = StudyMode::Quick;
};

/// Reads the command line into `options`; prints the usage and returns false on anything else.
bool ParseArguments(int argc, char* argv[], StudyOptions& options);

/// Creates the output folder `out` where it does not exist; prints why and returns false where it
/// is not a folder afterwards.
bool MakeOutputFolder(const std::string& out);

/// "smoke", "quick" or "full".
const char* ModeName(StudyMode mode);

/// What a mode measures in part 2 (the shading study).
struct StudyPlan
{
  StudyMode Mode = StudyMode::Quick;
  /// Tessellation levels n of the analytic surfaces: the sphere and ellipsoid have
  /// 2 n (n/2 - 1) triangles, the torus n^2.
  std::vector<int> Levels;
  std::vector<int> SphereExtra;   ///< further levels on the sphere only
  std::vector<int> FalloffLevels; ///< levels of the falloff scene's plane and sphere
  int BunnySubdivisions = 0;      ///< rows up to this many Loop subdivisions; the reference has
                                  ///< one more
  std::vector<long long> BunnyDecimated; ///< triangle targets of the decimated bunnies
  int Frames = 0;                        ///< timed frames per GPU configuration
  std::vector<std::string> Surfaces;     ///< the analytic surfaces
  int AOSamples = 16;                    ///< ambient occlusion rays per shading point
  std::vector<int> AOSweep;              ///< the AO sweep's sample counts (GPU pass)
  int AOReferenceSamples = 1024;         ///< the AO sweep's reference (same pass and frequency)
  int AOSweepLevel = 80;                 ///< the falloff level the AO sweep renders
};

/// The plan of `mode`.
StudyPlan PlanFor(StudyMode mode);

} // namespace vtkShadingStudy

#endif
