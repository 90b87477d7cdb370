// SPDX-License-Identifier: BSD-3-Clause
// vtkshade: renders a mesh file to a PNG with vtkVertexNormals and vtkBlinnPhongPass (or, with
// --cpu, or without a display, with the CPU reference renderer).
#include "vtkBlinnPhongPass.h"
#include "vtkShadingReferenceRenderer.h"
#include "vtkVertexNormals.h"

#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCompositeDataGeometryFilter.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkGLTFReader.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkGeometryFilter.h"
#include "vtkImageData.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkLight.h"
#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataReader.h"
#include "vtkPolyDataWriter.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace vtkshade
{
void* OpenDisplay();
void CloseDisplay(void* display);
}

namespace
{
constexpr const char* kUsage =
  R"(usage: vtkshade INPUT -o OUTPUT.png [options]

Renders a mesh (.ply .obj .stl .vtp .vtu .vtk .gltf .glb) with vertex normals and Blinn-Phong
shading and writes a PNG.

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
  --size WxH               image size (default 800x600)
  --camera az,el,zoom      degrees of azimuth and elevation and a zoom factor, after the auto-fit
  --cpu                    render with the CPU reference renderer (automatic without a display)
  --interactive            open a window (needs a display; -o, if given, is written first)
  --progress               always print the progress of the normals (default: large meshes only)
  --quiet                  print nothing on stdout
  -h, --help               this help
)";

// A bad command line or input: one line on stderr, then a non-zero exit.
struct Failure
{
  std::string Message;
  int Code;
};

[[noreturn]] void Usage(const std::string& message)
{
  throw Failure{ message + " (see vtkshade --help)", 2 };
}

[[noreturn]] void Fail(const std::string& message)
{
  throw Failure{ message, 1 };
}

// Collects VTK's errors and warnings instead of printing them, so that a failure is reported as
// one line.
class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override { this->Add(text, false); }
  void DisplayErrorText(const char* text) override { this->Add(text, true); }
  void DisplayWarningText(const char* text) override { this->Add(text, false); }
  void DisplayGenericWarningText(const char* text) override { this->Add(text, false); }
  void DisplayDebugText(const char*) override {}

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;

  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }

  // "ERROR: In file, line N\nvtkPLYReader (0x55d0): Cannot read...\n\n" -> "vtkPLYReader:
  // Cannot read..." on one line.
  static std::string Condense(const std::string& text)
  {
    std::istringstream in(text);
    std::string line, out;
    bool first = true;
    while (std::getline(in, line))
    {
      if (first && (line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0))
      {
        first = false;
        continue;
      }
      first = false;
      while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
      {
        line.pop_back();
      }
      if (line.empty())
      {
        continue;
      }
      out += (out.empty() ? "" : " ") + line;
    }
    // Drop the object's address: "vtkPLYReader (0x55d0a1b2c3d0): " -> "vtkPLYReader: ".
    const auto open = out.find(" (0x");
    const auto close = open == std::string::npos ? open : out.find("): ", open);
    if (close != std::string::npos && close < 80)
    {
      out.erase(open, close + 1 - open);
    }
    return out;
  }

protected:
  CapturingOutputWindow() = default;

  void Add(const char* text, bool error)
  {
    const std::string s = Condense(text ? text : "");
    if (!s.empty())
    {
      (error ? this->Errors : this->Warnings).push_back(s);
    }
  }
};
vtkStandardNewMacro(CapturingOutputWindow);

struct Light
{
  double Position[3];
  double Intensity;
  double Color[3];
};

struct Options
{
  std::string Input;
  std::string Output;
  int Frequency = vtkBlinnPhongPass::FRAGMENT;
  int Weighting = vtkVertexNormals::AREA;
  std::vector<Light> Lights;
  double Ambient[3] = { 1.0, 1.0, 1.0 };
  double Specular = 0.3;
  double SpecularPower = 40.0;
  bool Shadows = false;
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

double ParseNumber(const std::string& text, const std::string& option)
{
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v) ||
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
    else if (a == "--frequency")
    {
      const std::string v = value();
      if (v == "face")
      {
        o.Frequency = vtkBlinnPhongPass::FACE;
      }
      else if (v == "vertex")
      {
        o.Frequency = vtkBlinnPhongPass::VERTEX;
      }
      else if (v == "fragment")
      {
        o.Frequency = vtkBlinnPhongPass::FRAGMENT;
      }
      else
      {
        Usage("unknown frequency '" + v + "' (face, vertex or fragment)");
      }
    }
    else if (a == "--weighting")
    {
      const std::string v = value();
      if (v == "uniform")
      {
        o.Weighting = vtkVertexNormals::UNIFORM;
      }
      else if (v == "area")
      {
        o.Weighting = vtkVertexNormals::AREA;
      }
      else if (v == "angle")
      {
        o.Weighting = vtkVertexNormals::ANGLE;
      }
      else if (v == "max")
      {
        o.Weighting = vtkVertexNormals::MAX;
      }
      else
      {
        Usage("unknown weighting '" + v + "' (uniform, area, angle or max)");
      }
    }
    else if (a == "--light")
    {
      const std::vector<double> v = ParseList(value(), a);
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
    else if (a == "--ambient")
    {
      const std::vector<double> v = ParseList(value(), a);
      if (v.size() != 3 || v[0] < 0.0 || v[1] < 0.0 || v[2] < 0.0)
      {
        Usage("--ambient takes r,g,b (three non-negative numbers)");
      }
      std::copy(v.begin(), v.end(), o.Ambient);
    }
    else if (a == "--specular")
    {
      const std::vector<double> v = ParseList(value(), a);
      if (v.size() != 2 || v[0] < 0.0 || v[1] < 0.0)
      {
        Usage("--specular takes ks,p (two non-negative numbers)");
      }
      o.Specular = v[0];
      o.SpecularPower = v[1];
    }
    else if (a == "--shadows")
    {
      o.Shadows = true;
    }
    else if (a == "--ao")
    {
      o.AOSamples = ParseCount(value(), a, 0, 4096);
    }
    else if (a == "--size")
    {
      const std::string v = value();
      const auto x = v.find('x');
      if (x == std::string::npos)
      {
        Usage("--size takes WxH, got '" + v + "'");
      }
      o.Width = ParseCount(v.substr(0, x), "--size width", 1, 16384);
      o.Height = ParseCount(v.substr(x + 1), "--size height", 1, 16384);
    }
    else if (a == "--camera")
    {
      const std::vector<double> v = ParseList(value(), a);
      if (v.size() != 3 || v[2] <= 0.0)
      {
        Usage("--camera takes azimuth,elevation,zoom (zoom > 0)");
      }
      o.Azimuth = v[0];
      o.Elevation = v[1];
      o.Zoom = v[2];
    }
    else if (a == "--cpu")
    {
      o.CPU = true;
    }
    else if (a == "--interactive")
    {
      o.Interactive = true;
    }
    else if (a == "--progress")
    {
      o.Progress = true;
    }
    else if (a == "--quiet" || a == "-q")
    {
      o.Quiet = true;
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

std::string Lower(std::string s)
{
  std::transform(
    s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(tolower(c)); });
  return s;
}

std::string Extension(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  return Lower(path.substr(dot));
}

// Runs an algorithm and turns the VTK errors it reports into a Failure.
void UpdateOrFail(vtkAlgorithm* algorithm, CapturingOutputWindow* log, const std::string& what)
{
  log->Clear();
  algorithm->Update();
  if (!log->Errors.empty())
  {
    Fail(what + ": " + log->Errors.front());
  }
}

// Reads a mesh file as poly data (surfaces of volumetric data sets, composite data combined).
vtkSmartPointer<vtkPolyData> Load(const std::string& path, CapturingOutputWindow* log)
{
  struct stat st;
  if (stat(path.c_str(), &st) != 0)
  {
    Fail("cannot open '" + path + "': " + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode))
  {
    Fail("cannot read '" + path + "': it is a directory");
  }
  if (FILE* f = std::fopen(path.c_str(), "rb"))
  {
    std::fclose(f);
  }
  else
  {
    Fail("cannot open '" + path + "': " + std::strerror(errno));
  }
  if (st.st_size == 0)
  {
    Fail("cannot read '" + path + "': the file is empty");
  }

  const std::string ext = Extension(path);
  const std::string what = "cannot read '" + path + "'";
  vtkSmartPointer<vtkDataObject> data;
  if (ext == ".ply")
  {
    vtkNew<vtkPLYReader> r;
    r->SetFileName(path.c_str());
    if (!r->CanReadFile(path.c_str()))
    {
      Fail(what + ": not a PLY file");
    }
    UpdateOrFail(r, log, what);
    data = r->GetOutputDataObject(0);
  }
  else if (ext == ".obj")
  {
    vtkNew<vtkOBJReader> r;
    r->SetFileName(path.c_str());
    UpdateOrFail(r, log, what);
    data = r->GetOutputDataObject(0);
  }
  else if (ext == ".stl")
  {
    vtkNew<vtkSTLReader> r;
    r->SetFileName(path.c_str());
    UpdateOrFail(r, log, what);
    data = r->GetOutputDataObject(0);
  }
  else if (ext == ".vtp")
  {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(path.c_str());
    if (!r->CanReadFile(path.c_str()))
    {
      Fail(what + ": not a VTK XML poly data (.vtp) file");
    }
    UpdateOrFail(r, log, what);
    data = r->GetOutputDataObject(0);
  }
  else if (ext == ".vtu")
  {
    vtkNew<vtkXMLUnstructuredGridReader> r;
    r->SetFileName(path.c_str());
    if (!r->CanReadFile(path.c_str()))
    {
      Fail(what + ": not a VTK XML unstructured grid (.vtu) file");
    }
    UpdateOrFail(r, log, what);
    data = r->GetOutputDataObject(0);
  }
  else if (ext == ".vtk")
  {
    vtkNew<vtkGenericDataObjectReader> r;
    r->SetFileName(path.c_str());
    UpdateOrFail(r, log, what);
    data = r->GetOutput();
    if (!data)
    {
      Fail(what + ": not a legacy VTK data file");
    }
  }
  else if (ext == ".gltf" || ext == ".glb")
  {
    vtkNew<vtkGLTFReader> r;
    r->SetFileName(path.c_str());
    UpdateOrFail(r, log, what);
    data = r->GetOutputDataObject(0);
  }
  else
  {
    Fail("unsupported file type '" + (ext.empty() ? path : ext) +
      "' (.ply .obj .stl .vtp .vtu .vtk .gltf .glb)");
  }
  if (!data)
  {
    Fail(what + ": the reader produced no data");
  }

  vtkSmartPointer<vtkPolyData> poly = vtkPolyData::SafeDownCast(data);
  if (!poly)
  {
    vtkSmartPointer<vtkAlgorithm> surface;
    if (data->IsA("vtkCompositeDataSet"))
    {
      surface = vtkSmartPointer<vtkCompositeDataGeometryFilter>::New();
    }
    else if (data->IsA("vtkDataSet"))
    {
      surface = vtkSmartPointer<vtkGeometryFilter>::New();
    }
    else
    {
      Fail(what + ": a " + data->GetClassName() + " is not a mesh");
    }
    surface->SetInputDataObject(0, data);
    UpdateOrFail(surface, log, "cannot extract the surface of '" + path + "'");
    poly = vtkPolyData::SafeDownCast(surface->GetOutputDataObject(0));
  }
  if (!poly || poly->GetNumberOfPoints() == 0)
  {
    Fail(what + ": no points (empty or not a valid " + ext + " file)");
  }
  return poly;
}

// Load() in a child process: some VTK readers abort or crash on corrupt files (vtkPLYReader
// calls exit() or dereferences garbage on a truncated body), which no error observer can catch.
// The child reads the file and sends the poly data back through a pipe (binary legacy format);
// a child that dies becomes one error line. The child's stderr (the PLY library prints there)
// is discarded: its VTK errors come back through the pipe as the failure message.
vtkSmartPointer<vtkPolyData> LoadIsolated(const std::string& path, CapturingOutputWindow* log)
{
  int fds[2];
  if (pipe(fds) != 0)
  {
    return Load(path, log);
  }
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0)
  {
    close(fds[0]);
    close(fds[1]);
    return Load(path, log);
  }
  if (pid == 0)
  {
    close(fds[0]);
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0)
    {
      dup2(null, STDERR_FILENO);
    }
    std::string payload;
    try
    {
      vtkSmartPointer<vtkPolyData> poly = Load(path, log);
      vtkNew<vtkPolyDataWriter> writer;
      writer->SetInputData(poly);
      writer->SetFileTypeToBinary();
      writer->WriteToOutputStringOn();
      writer->Write();
      payload = "D" + writer->GetOutputStdString();
    }
    catch (const Failure& f)
    {
      payload = "E" + f.Message;
    }
    const char* p = payload.data();
    size_t left = payload.size();
    while (left > 0)
    {
      const ssize_t n = write(fds[1], p, left);
      if (n < 0 && errno == EINTR)
      {
        continue;
      }
      if (n <= 0)
      {
        _exit(3);
      }
      p += n;
      left -= static_cast<size_t>(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string data;
  std::vector<char> buffer(1 << 16);
  while (true)
  {
    const ssize_t n = read(fds[0], buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      break;
    }
    data.append(buffer.data(), static_cast<size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || data.empty())
  {
    const std::string how = WIFSIGNALED(status)
      ? std::string("crashed: ") + strsignal(WTERMSIG(status))
      : "exited with status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    Fail("cannot read '" + path + "': the reader " + how + " (corrupt or truncated file?)");
  }
  if (data[0] == 'E')
  {
    Fail(data.substr(1));
  }
  if (data.size() - 1 > static_cast<size_t>(std::numeric_limits<int>::max()))
  {
    Fail("cannot read '" + path + "': the mesh is too large to pass between processes");
  }
  vtkNew<vtkPolyDataReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetBinaryInputString(data.data() + 1, static_cast<int>(data.size() - 1));
  UpdateOrFail(reader, log, "cannot read '" + path + "'");
  vtkSmartPointer<vtkPolyData> poly = reader->GetOutput();
  return poly;
}

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Prints the progress of a filter in steps of 10%.
struct ProgressPrinter
{
  std::string Label;
  int Printed = -1;

  static void Callback(vtkObject* caller, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<ProgressPrinter*>(clientData);
    const double p = static_cast<vtkAlgorithm*>(caller)->GetProgress();
    const int step = static_cast<int>(std::floor(p * 10.0 + 1e-9));
    if (step > self->Printed)
    {
      self->Printed = step;
      std::cout << self->Label << ": " << 10 * step << "%" << std::endl;
    }
  }
};

// The default light rig, positioned relative to the camera so that the mesh is lit from the
// viewer's side whatever --camera says: a key light (upper left), a fill light (right, low) and a
// rim light (behind, above). Intensities are scaled by the squared distance, so the irradiance
// at the mesh does not depend on its size.
std::vector<Light> DefaultRig(vtkCamera* camera, const double centre[3], double radius)
{
  double dop[3], up[3], right[3];
  camera->GetDirectionOfProjection(dop);
  camera->GetViewUp(up);
  vtkMath::Cross(dop, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, dop, up);
  vtkMath::Normalize(up);
  struct Spec
  {
    double Back, Up, Right, Irradiance;
  };
  const Spec specs[3] = { { 1.0, 0.8, -0.7, 1.4 }, { 0.8, -0.2, 1.0, 0.45 },
    { -1.0, 1.0, 0.3, 0.8 } };
  const double distance = 4.0 * radius;
  std::vector<Light> rig;
  for (const Spec& s : specs)
  {
    double d[3];
    for (int k = 0; k < 3; ++k)
    {
      d[k] = -s.Back * dop[k] + s.Up * up[k] + s.Right * right[k];
    }
    vtkMath::Normalize(d);
    Light l;
    for (int k = 0; k < 3; ++k)
    {
      l.Position[k] = centre[k] + distance * d[k];
      l.Color[k] = 1.0;
    }
    // Irradiance measured at the near side of the bounding sphere.
    l.Intensity = s.Irradiance * (distance - radius) * (distance - radius);
    rig.push_back(l);
  }
  return rig;
}

void WritePNG(vtkImageData* image, const std::string& path, CapturingOutputWindow* log)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  log->Clear();
  writer->Write();
  if (!log->Errors.empty() || writer->GetErrorCode() != 0)
  {
    Fail("cannot write '" + path + "'" + (log->Errors.empty() ? "" : ": " + log->Errors.front()));
  }
}

int Run(int argc, char* argv[], CapturingOutputWindow* log)
{
  const Options o = ParseArguments(argc, argv);
  const bool say = !o.Quiet;
  static const char* frequencies[] = { "face", "vertex", "fragment" };
  static const char* weightings[] = { "uniform", "area", "angle", "max" };

  // Load.
  auto start = Clock::now();
  vtkSmartPointer<vtkPolyData> input = LoadIsolated(o.Input, log);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(input);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  UpdateOrFail(triangles, log, "cannot triangulate '" + o.Input + "'");
  vtkPolyData* surface = triangles->GetOutput();
  if (surface->GetNumberOfPolys() == 0)
  {
    Fail("'" + o.Input + "' has no polygons (" + std::to_string(input->GetNumberOfPoints()) +
      " points, " + std::to_string(input->GetNumberOfCells()) + " cells, none of them faces)");
  }
  const double loadTime = Seconds(start);

  // Normals.
  start = Clock::now();
  vtkNew<vtkVertexNormals> normals;
  normals->SetInputData(surface);
  normals->SetWeighting(o.Weighting);
  ProgressPrinter progress{ "normals" };
  vtkNew<vtkCallbackCommand> progressCommand;
  progressCommand->SetCallback(ProgressPrinter::Callback);
  progressCommand->SetClientData(&progress);
  if (say && (o.Progress || surface->GetNumberOfPolys() >= 500000))
  {
    normals->AddObserver(vtkCommand::ProgressEvent, progressCommand);
  }
  UpdateOrFail(normals, log, "cannot compute the normals of '" + o.Input + "'");
  vtkPolyData* mesh = normals->GetOutput();
  if (mesh->GetNumberOfPolys() == 0 || !mesh->GetPointData()->GetNormals())
  {
    Fail("cannot compute the normals of '" + o.Input + "'");
  }
  const double normalsTime = Seconds(start);

  double bounds[6];
  mesh->GetBounds(bounds);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  if (!(radius > 0.0) || !std::isfinite(radius))
  {
    Fail("'" + o.Input + "' has no extent (all its points coincide)");
  }

  // Scene: a neutral material, the lights, the camera.
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(0.8, 0.8, 0.8);
  property->SetAmbient(0.1);
  property->SetDiffuse(0.8);
  property->SetSpecular(o.Specular);
  property->SetSpecularColor(1.0, 1.0, 1.0);
  property->SetSpecularPower(std::min(o.SpecularPower, 128.0));
  vtkBlinnPhongPass::SetActorSpecularPower(actor, o.SpecularPower);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetAmbient(o.Ambient[0], o.Ambient[1], o.Ambient[2]);
  renderer->SetBackground(0.12, 0.12, 0.14);
  renderer->AutomaticLightCreationOff();

  // Auto-fit: the bounding sphere fills the smaller field of view (as vtkRenderer::ResetCamera,
  // computed here so the CPU path, which has no window, frames the same way).
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetViewAngle(30.0);
  const double aspect = static_cast<double>(o.Width) / o.Height;
  double half = vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle());
  if (aspect < 1.0)
  {
    half = std::atan(std::tan(half) * aspect);
  }
  const double distance = radius / std::sin(half);
  camera->SetFocalPoint(centre[0], centre[1], centre[2]);
  camera->SetPosition(centre[0], centre[1], centre[2] + distance);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->Azimuth(o.Azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(o.Zoom);
  camera->SetClippingRange(
    std::max(distance - 1.5 * radius, 1e-3 * radius), distance + 1.5 * radius);

  const std::vector<Light> lights =
    o.Lights.empty() ? DefaultRig(camera, centre, radius) : o.Lights;
  for (const Light& l : lights)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(90.0);
    light->SetPosition(l.Position[0], l.Position[1], l.Position[2]);
    light->SetFocalPoint(centre[0], centre[1], centre[2]);
    light->SetColor(l.Color[0], l.Color[1], l.Color[2]);
    light->SetIntensity(l.Intensity);
    renderer->AddLight(light);
  }

  // Which renderer: the GPU pass when a display can be opened, else the CPU reference.
  // Shadows and AO (both renderers) follow the VTK convention: vtkRenderer::UseShadows.
  renderer->SetUseShadows(o.Shadows);
  void* display = nullptr;
  std::string note;
  if (!o.CPU)
  {
    display = vtkshade::OpenDisplay();
    if (!display)
    {
      note = "no X display, using the CPU reference renderer";
    }
  }
  struct DisplayGuard
  {
    void* D;
    ~DisplayGuard() { vtkshade::CloseDisplay(this->D); }
  } displayGuard{ display };
  if (o.Interactive && !display)
  {
    if (o.Output.empty())
    {
      Fail("--interactive needs an X display and the GPU pass (not --cpu)");
    }
    note += std::string(note.empty() ? "" : "; ") + "--interactive ignored (no window)";
  }
  if (say && !note.empty())
  {
    std::cout << "note: " << note << "\n";
  }

  start = Clock::now();
  vtkNew<vtkImageData> image;
  const char* engine = "gpu";
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkBlinnPhongPass> pass;
  if (display)
  {
    pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
    pass->SetFrequency(o.Frequency);
    pass->SetAmbientOcclusionSamples(o.AOSamples);
    renderer->SetPass(pass);
    window->SetMultiSamples(0);
    window->SetSize(o.Width, o.Height);
    window->SetWindowName("vtkshade");
    window->SetOffScreenRendering(o.Interactive ? 0 : 1);
    window->AddRenderer(renderer);
    log->Clear();
    window->Render();
    if (!log->Errors.empty())
    {
      Fail("rendering failed: " + log->Errors.front());
    }
    if (!o.Output.empty())
    {
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(window);
      grab->SetInputBufferTypeToRGB();
      grab->ReadFrontBufferOff();
      UpdateOrFail(grab, log, "cannot read the rendered image");
      image->DeepCopy(grab->GetOutput());
    }
  }
  else
  {
    engine = "cpu";
    vtkNew<vtkShadingReferenceRenderer> reference;
    reference->SetFrequency(o.Frequency);
    reference->SetAmbientOcclusionSamples(o.AOSamples);
    log->Clear();
    if (!reference->Render(renderer, o.Width, o.Height, image) || !log->Errors.empty())
    {
      Fail("rendering failed" + (log->Errors.empty() ? "" : ": " + log->Errors.front()));
    }
  }
  const double renderTime = Seconds(start);

  if (!o.Output.empty())
  {
    WritePNG(image, o.Output, log);
  }
  if (say)
  {
    std::cout << "mesh: " << mesh->GetNumberOfPoints() << " points, " << mesh->GetNumberOfPolys()
              << " triangles; normals: " << weightings[o.Weighting]
              << "; frequency: " << frequencies[o.Frequency] << "; " << lights.size()
              << (o.Lights.empty() ? " default lights" : " lights")
              << (o.Shadows ? "; shadows" : "")
              << (o.AOSamples > 0 ? "; AO " + std::to_string(o.AOSamples) + " rays" : "") << "\n";
    char line[160];
    std::snprintf(line, sizeof(line),
      "time: load %.3f s, normals %.3f s, render %.3f s (%s, %dx%d)", loadTime, normalsTime,
      renderTime, engine, o.Width, o.Height);
    std::cout << line << "\n";
    if (!o.Output.empty())
    {
      std::cout << "wrote " << o.Output << "\n";
    }
  }

  if (o.Interactive && display)
  {
    std::cout.flush();
    vtkNew<vtkRenderWindowInteractor> interactor;
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    interactor->SetInteractorStyle(style);
    interactor->SetRenderWindow(window);
    interactor->Initialize();
    window->Render();
    interactor->Start();
  }
  renderer->SetPass(nullptr);
  pass->ReleaseGraphicsResources(window);
  return 0;
}
}

int main(int argc, char* argv[])
{
  // VTK's messages are captured: a failure is reported as one line of our own.
  vtkNew<CapturingOutputWindow> log;
  vtkOutputWindow::SetInstance(log);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  int rc = 0;
  try
  {
    rc = Run(argc, argv, log);
  }
  catch (const Failure& f)
  {
    std::string message = f.Message;
    std::replace(message.begin(), message.end(), '\n', ' ');
    std::cerr << "vtkshade: " << message << std::endl;
    rc = f.Code;
  }
  vtkOutputWindow::SetInstance(nullptr);
  return rc;
}
