// SPDX-License-Identifier: BSD-3-Clause
// vtkshade's command line: the Options it parses into, and the usage text (vtkshade --help).
#ifndef vtkshadeArguments_h
#define vtkshadeArguments_h

#include "vtkBlinnPhongPass.h"
#include "vtkVertexNormals.h"

#include <string>
#include <vector>

namespace vtkshade
{

/// A positional scene light (--light x,y,z,I[,r,g,b], or one of the default rig's).
struct Light
{
  double Position[3];
  double Intensity;
  double Color[3];
};

/// The command line, with the tool's defaults.
struct Options
{
  std::string Input;
  std::string Output;     // empty with --interactive and no -o
  std::string Irradiance; // --write-irradiance OUT.vtp (empty: none)
  int Frequency = vtkBlinnPhongPass::FRAGMENT;
  int Weighting = vtkVertexNormals::AREA;
  std::vector<Light> Lights; // empty: the default rig (see vtkshadeScene.h)
  double Ambient[3] = { 1.0, 1.0, 1.0 };
  double Specular = 0.3;
  double SpecularPower = 40.0;
  bool Shadows = false;
  bool Ground = false; // --ground: a ground plane under the mesh (see vtkshadeScene.h)
  int AOSamples = 0;
  int Width = 800;
  int Height = 600;
  double Azimuth = 0.0;
  double Elevation = 0.0;
  double Zoom = 1.0;
  bool CPU = false;
  bool Interactive = false;
  bool Progress = false;
  bool Quiet = false;
};

/// Parses argv. -h/--help prints the usage on stdout and exits 0; a bad command line throws
/// Usage() (exit status 2), naming the option at fault.
Options ParseArguments(int argc, char* argv[]);

/// The names the command line uses for a vtkBlinnPhongPass frequency ("face", ...) and a
/// vtkVertexNormals weighting ("uniform", ...).
const char* FrequencyName(int frequency);
const char* WeightingName(int weighting);

} // namespace vtkshade

#endif
