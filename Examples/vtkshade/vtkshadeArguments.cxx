// SPDX-License-Identifier: BSD-3-Clause
// See vtkshadeArguments.h.
#include "vtkshadeArguments.h"

#include "vtkshadeErrors.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace vtkshade
{
namespace
{
constexpr const char* kUsage =
  R"(usage: vtkshade INPUT -o OUTPUT.png [options]

Renders a mesh (.ply .obj .stl .off .vtp .vtu .vtk .gltf .glb) with vertex normals and
Blinn-Phong shading and writes a PNG. OFF: ASCII OFF, COFF, NOFF..., polygons of any size.

options:
  -o, --output FILE        the PNG to write (required unless --interactive)
  --frequency F            face | vertex | fragment (default fragment)
  --weighting W            normals: uniform | area | angle | max (default area)
  --light x,y,z,I[,r,g,b]  a positional scene light in world coordinates, intensity I with 1/r^2
                           falloff, optional colour (repeatable; default: a 3-light rig scaled to
                           the mesh)
  --ambient r,g,b          the renderer's ambient light Ia (default 1,1,1; the material's ka is 0.1)
  --specular ks,p          specular coefficient and power (default 0.3,40; any p >= 0)
  --shadows                shadows (Embree occlusion rays, at the shading frequency)
  --ao N                   ambient occlusion with N rays per shading point
  --ground                 add a grey ground plane under the mesh (perpendicular to +y, the
                           view-up before --camera; 1% of the box's diagonal below it, a square
                           3x its larger horizontal extent) for the shadows and AO to fall on
  --write-irradiance F.vtp also write the mesh with vtkLightVisibility's arrays (LightVisibility
                           per light, Irradiance, AmbientOcclusion with --ao) at its points,
                           under the same lights (vtkXMLPolyDataWriter)
  --size WxH               image size (default 800x600)
  --camera az,el,zoom      degrees of azimuth and elevation and a zoom factor, after the auto-fit
  --cpu                    render with the CPU reference renderer (automatic without a display)
  --interactive            open a window (needs a display; -o, if given, is written first)
  --progress               always print the progress of the normals (default: large meshes only)
  --quiet                  print nothing on stdout
  -h, --help               this help
)";

// Indexed by the enums' values (vtkBlinnPhongPass::FACE..FRAGMENT, vtkVertexNormals::UNIFORM..MAX).
const std::vector<std::string> kFrequencies = { "face", "vertex", "fragment" };
const std::vector<std::string> kWeightings = { "uniform", "area", "angle", "max" };
static_assert(vtkBlinnPhongPass::FACE == 0 && vtkBlinnPhongPass::FRAGMENT == 2, "frequencies");
static_assert(vtkVertexNormals::UNIFORM == 0 && vtkVertexNormals::MAX == 3, "weightings");

double ParseNumber(const std::string& text, const std::string& option)
{
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  // ERANGE is set for an underflow too (a denormal, or a number that rounds to 0): that is a
  // finite number and accepted; an overflow gives +-HUGE_VAL and is rejected as not finite.
  if (text.empty() || end == begin || *end != '\0' || !std::isfinite(v) ||
    std::isspace(static_cast<unsigned char>(text[0])))
  {
    Usage("bad number '" + text + "' in " + option);
  }
  return v;
}

std::vector<double> ParseList(const std::string& text, const std::string& option)
{
  std::vector<double> values;
  std::string::size_type start = 0;
  while (true)
  {
    const auto comma = text.find(',', start);
    values.push_back(ParseNumber(text.substr(start, comma - start), option));
    if (comma == std::string::npos)
    {
      break;
    }
    start = comma + 1;
  }
  return values;
}

int ParseCount(const std::string& text, const std::string& option, int minimum, int maximum)
{
  const double v = ParseNumber(text, option);
  if (v != std::floor(v) || v < minimum || v > maximum)
  {
    Usage(option + " must be an integer in [" + std::to_string(minimum) + ", " +
      std::to_string(maximum) + "], got '" + text + "'");
  }
  return static_cast<int>(v);
}

// The index of text in names, or Usage("unknown KIND 'text' (a, b or c)").
int ParseName(
  const std::string& text, const std::string& kind, const std::vector<std::string>& names)
{
  const auto found = std::find(names.begin(), names.end(), text);
  if (found == names.end())
  {
    std::string choices;
    for (size_t k = 0; k < names.size(); ++k)
    {
      choices += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
    }
    Usage("unknown " + kind + " '" + text + "' (" + choices + ")");
  }
  return static_cast<int>(found - names.begin());
}

// The options that take a value: each parses its value into the Options.
void ParseFrequency(const std::string&, const std::string& v, Options& o)
{
  o.Frequency = ParseName(v, "frequency", kFrequencies);
}

void ParseWeighting(const std::string&, const std::string& v, Options& o)
{
  o.Weighting = ParseName(v, "weighting", kWeightings);
}

void ParseLight(const std::string& option, const std::string& text, Options& o)
{
  const std::vector<double> v = ParseList(text, option);
  if (v.size() != 4 && v.size() != 7)
  {
    Usage("--light takes x,y,z,intensity or x,y,z,intensity,r,g,b");
  }
  Light l{ { v[0], v[1], v[2] }, v[3], { 1.0, 1.0, 1.0 } };
  if (v.size() == 7)
  {
    std::copy(v.begin() + 4, v.end(), l.Color);
  }
  if (l.Intensity < 0.0 || l.Color[0] < 0.0 || l.Color[1] < 0.0 || l.Color[2] < 0.0)
  {
    Usage("--light intensity and colour must not be negative");
  }
  o.Lights.push_back(l);
}

void ParseAmbient(const std::string& option, const std::string& text, Options& o)
{
  const std::vector<double> v = ParseList(text, option);
  if (v.size() != 3 || v[0] < 0.0 || v[1] < 0.0 || v[2] < 0.0)
  {
    Usage("--ambient takes r,g,b (three non-negative numbers)");
  }
  std::copy(v.begin(), v.end(), o.Ambient);
}

void ParseSpecular(const std::string& option, const std::string& text, Options& o)
{
  const std::vector<double> v = ParseList(text, option);
  if (v.size() != 2 || v[0] < 0.0 || v[1] < 0.0)
  {
    Usage("--specular takes ks,p (two non-negative numbers)");
  }
  o.Specular = v[0];
  o.SpecularPower = v[1];
}

void ParseAO(const std::string& option, const std::string& text, Options& o)
{
  o.AOSamples = ParseCount(text, option, 0, 4096);
}

void ParseIrradiance(const std::string& option, const std::string& v, Options& o)
{
  if (v.empty())
  {
    Usage("empty file name for " + option);
  }
  o.Irradiance = v;
}

void ParseSize(const std::string&, const std::string& v, Options& o)
{
  const auto x = v.find('x');
  if (x == std::string::npos)
  {
    Usage("--size takes WxH, got '" + v + "'");
  }
  o.Width = ParseCount(v.substr(0, x), "--size width", 1, 16384);
  o.Height = ParseCount(v.substr(x + 1), "--size height", 1, 16384);
}

void ParseCamera(const std::string& option, const std::string& text, Options& o)
{
  const std::vector<double> v = ParseList(text, option);
  if (v.size() != 3 || v[2] <= 0.0)
  {
    Usage("--camera takes azimuth,elevation,zoom (zoom > 0)");
  }
  o.Azimuth = v[0];
  o.Elevation = v[1];
  o.Zoom = v[2];
}

using ValueParser = void (*)(const std::string& option, const std::string& value, Options& o);
struct ValueOption
{
  const char* Name;
  ValueParser Parse;
};
const ValueOption kValueOptions[] = { { "--frequency", ParseFrequency },
  { "--weighting", ParseWeighting }, { "--light", ParseLight }, { "--ambient", ParseAmbient },
  { "--specular", ParseSpecular }, { "--ao", ParseAO }, { "--write-irradiance", ParseIrradiance },
  { "--size", ParseSize }, { "--camera", ParseCamera } };

// The options without a value: each sets one of the Options.
struct FlagOption
{
  const char* Name;
  bool Options::*Flag;
};
const FlagOption kFlagOptions[] = { { "--shadows", &Options::Shadows },
  { "--ground", &Options::Ground }, { "--cpu", &Options::CPU },
  { "--interactive", &Options::Interactive }, { "--progress", &Options::Progress },
  { "--quiet", &Options::Quiet }, { "-q", &Options::Quiet } };

ValueParser FindValueOption(const std::string& name)
{
  for (const ValueOption& option : kValueOptions)
  {
    if (name == option.Name)
    {
      return option.Parse;
    }
  }
  return nullptr;
}

bool Options::*FindFlagOption(const std::string& name)
{
  for (const FlagOption& option : kFlagOptions)
  {
    if (name == option.Name)
    {
      return option.Flag;
    }
  }
  return nullptr;
}
} // namespace

Options ParseArguments(int argc, char* argv[])
{
  Options o;
  bool haveOutput = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        Usage("option " + a + " needs a value");
      }
      return argv[++i];
    };
    if (a == "-h" || a == "--help")
    {
      std::cout << kUsage;
      std::exit(0);
    }
    else if (a == "-o" || a == "--output")
    {
      o.Output = value();
      haveOutput = true;
      if (o.Output.empty())
      {
        Usage("empty output file name");
      }
    }
    else if (const ValueParser parse = FindValueOption(a))
    {
      parse(a, value(), o);
    }
    else if (bool Options::*const flag = FindFlagOption(a))
    {
      o.*flag = true;
    }
    else if (a.size() > 1 && a[0] == '-')
    {
      Usage("unknown option '" + a + "'");
    }
    else if (o.Input.empty())
    {
      o.Input = a;
    }
    else
    {
      Usage("more than one input file ('" + o.Input + "' and '" + a + "')");
    }
  }
  if (o.Input.empty())
  {
    Usage("no input file");
  }
  if (!haveOutput && !o.Interactive)
  {
    Usage("no output file (-o OUTPUT.png)");
  }
  return o;
}

const char* FrequencyName(int frequency)
{
  return kFrequencies[frequency].c_str();
}

const char* WeightingName(int weighting)
{
  return kWeightings[weighting].c_str();
}

} // namespace vtkshade
