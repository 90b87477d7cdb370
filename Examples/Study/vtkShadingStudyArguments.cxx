// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingStudyArguments.h"

#include <cstdio>
#include <cstring>
#include <sys/stat.h>

namespace vtkShadingStudy
{

bool ParseArguments(int argc, char* argv[], StudyOptions& options)
{
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
    {
      options.Out = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--full"))
    {
      options.Mode = StudyMode::Full;
    }
    else if (!std::strcmp(argv[i], "--smoke"))
    {
      options.Mode = StudyMode::Smoke;
    }
    else
    {
      std::fprintf(stderr, "usage: %s [--out DIR] [--full | --smoke]\n", argv[0]);
      return false;
    }
  }
  return true;
}

bool MakeOutputFolder(const std::string& out)
{
  ::mkdir(out.c_str(), 0755);
  struct stat st;
  if (::stat(out.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
  {
    std::fprintf(stderr, "vtkshading-study: cannot create output folder '%s'\n", out.c_str());
    return false;
  }
  return true;
}

const char* ModeName(StudyMode mode)
{
  return mode == StudyMode::Full ? "full" : (mode == StudyMode::Smoke ? "smoke" : "quick");
}

StudyPlan PlanFor(StudyMode mode)
{
  StudyPlan p;
  p.Mode = mode;
  p.Levels = { 10, 20, 40, 80, 160, 320, 640 };
  p.SphereExtra = { 1000 }; // quick: the ~1M-triangle level on the sphere only
  p.FalloffLevels = { 10, 20, 40, 80, 160, 320 };
  p.BunnySubdivisions = 3;
  p.BunnyDecimated = { 100, 400, 1600 };
  p.Frames = 7;
  if (mode == StudyMode::Full)
  {
    p.Levels = { 10, 20, 40, 80, 160, 320, 640, 1000, 1414 };
    p.SphereExtra.clear();
    p.FalloffLevels.push_back(640);
    p.BunnySubdivisions = 4;
    p.Frames = 9;
  }
  else if (mode == StudyMode::Smoke)
  {
    p.Levels = { 10, 20, 40 };
    p.SphereExtra.clear();
    p.FalloffLevels = { 10, 20 };
    p.BunnySubdivisions = 0;
    p.BunnyDecimated = { 400, 1600 };
    p.Frames = 3;
    p.AOSweepLevel = 10;
  }
  p.Surfaces = { "sphere", "torus", "ellipsoid" };
  p.AOSamples = 16;
  p.AOSweep = { 1, 2, 4, 8, 16, 32, 64 };
  p.AOReferenceSamples = 1024;
  return p;
}

} // namespace vtkShadingStudy
