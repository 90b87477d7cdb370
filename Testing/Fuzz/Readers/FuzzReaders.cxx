// SPDX-License-Identifier: BSD-3-Clause
// Fuzz harness 4: bytes -> vtkshade's input paths, one per case (the first byte picks):
// - a file: the rest of the bytes written as a .ply .obj .stl .vtp .vtu .vtk .gltf .glb .off
//   (or unknown) file, its extension in a random case, read by vtkshade::LoadSurface (the
//   reader in its child process, the payload, the validation, the triangulation);
// - a data set as a reader could return it (poly data or an unstructured grid with ids out of
//   range, inconsistent offsets, too few cell types, short attribute arrays) -> SurfaceOf ->
//   the payload round trip -> Triangulated, all in this process;
// - a command line: the bytes split into arguments -> vtkshade::ParseArguments.
//
// The promise checked: no crash; either one Failure with a printable (escaped) message, or a
// surface of triangles whose ids are all in range (and, for a command line, options with finite
// numbers and a positive size).
#include "vtkShadingFuzzPolyData.h"

#include "vtkshadeArguments.h"
#include "vtkshadeErrors.h"
#include "vtkshadeLoad.h"
#include "vtkshadeValidate.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

using vtkShadingFuzz::Input;

namespace
{

vtkshade::CapturingOutputWindow* Log()
{
  static vtkshade::CapturingOutputWindow* log = []
  {
    vtkshade::CapturingOutputWindow* w = vtkshade::CapturingOutputWindow::New();
    vtkOutputWindow::SetInstance(w);
    return w;
  }();
  return log;
}

const std::string& Folder()
{
  static const std::string folder = []
  {
    char tmpl[] = "/tmp/vtkshading-fuzz-readers-XXXXXX";
    const char* made = mkdtemp(tmpl);
    return std::string(made ? made : "/tmp");
  }();
  return folder;
}

void CheckMessage(const std::string& message)
{
  VTKSHADING_FUZZ_CHECK(!message.empty(), "a failure says why");
  for (const char c : vtkshade::EscapeControl(message))
  {
    const auto b = static_cast<unsigned char>(c);
    VTKSHADING_FUZZ_CHECK(b >= 0x20 && b != 0x7f, "escaped error line is printable");
  }
}

void CheckSurface(vtkPolyData* surface)
{
  VTKSHADING_FUZZ_CHECK(surface && surface->GetNumberOfPolys() > 0, "a surface has triangles");
  VTKSHADING_FUZZ_CHECK(vtkshade::DataSetProblem(surface).empty(), "the surface is consistent");
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* polys = surface->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, npts, ids);
    VTKSHADING_FUZZ_CHECK(npts == 3, "triangles only");
  }
}

void FromFile(Input& in)
{
  static const char* const extensions[] = { ".ply", ".obj", ".stl", ".vtp", ".vtu", ".vtk", ".gltf",
    ".glb", ".off", ".xyz", "" };
  std::string ext = extensions[in.Int(0, 10)];
  for (char& c : ext)
  {
    c = in.OneIn(4) ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
  }
  const std::string path = Folder() + "/input" + ext;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    const std::string body = in.Rest();
    out.write(body.data(), static_cast<std::streamsize>(body.size()));
  }
  try
  {
    CheckSurface(vtkshade::LoadSurface(path, Log()));
  }
  catch (const vtkshade::Failure& f)
  {
    CheckMessage(f.Message);
  }
  unlink(path.c_str());
}

vtkSmartPointer<vtkDataObject> Grid(Input& in)
{
  vtkSmartPointer<vtkPolyData> pd = vtkShadingFuzz::FuzzPolyData(in);
  if (in.Bool())
  {
    return pd;
  }
  auto ug = vtkSmartPointer<vtkUnstructuredGrid>::New();
  ug->SetPoints(pd->GetPoints());
  ug->GetPointData()->ShallowCopy(pd->GetPointData());
  vtkSmartPointer<vtkCellArray> cells = vtkShadingFuzz::FuzzCells(in, pd->GetNumberOfPoints(), 8);
  vtkNew<vtkUnsignedCharArray> types;
  static const unsigned char kinds[] = { VTK_VERTEX, VTK_LINE, VTK_TRIANGLE, VTK_QUAD, VTK_POLYGON,
    VTK_TETRA, VTK_HEXAHEDRON, VTK_WEDGE, VTK_PYRAMID, VTK_TRIANGLE_STRIP, VTK_EMPTY_CELL };
  const vtkIdType ntypes =
    in.OneIn(16) ? in.Int(0, cells->GetNumberOfCells()) : cells->GetNumberOfCells();
  for (vtkIdType c = 0; c < ntypes; ++c)
  {
    types->InsertNextValue(kinds[in.Int(0, sizeof(kinds) - 1)]);
  }
  ug->SetCells(types, cells);
  return ug;
}

void FromDataSet(Input& in)
{
  vtkSmartPointer<vtkDataObject> data = Grid(in);
  const std::string what = "cannot read 'fuzz'";
  try
  {
    vtkSmartPointer<vtkPolyData> poly = vtkshade::SurfaceOf(data, what, Log());
    vtkSmartPointer<vtkPolyData> back =
      vtkshade::FromPayload(vtkshade::ToPayload(poly), what, Log());
    CheckSurface(vtkshade::Triangulated(back, "fuzz", Log()));
  }
  catch (const vtkshade::Failure& f)
  {
    CheckMessage(f.Message);
  }
}

void FromCommandLine(Input& in)
{
  static const char* const words[] = { "-o", "--frequency", "--weighting", "--light", "--ambient",
    "--specular", "--ao", "--camera", "--size", "--shadows", "--ground", "--cpu", "--progress",
    "--quiet", "--write-irradiance", "--interactive", "face", "fragment", "max", "1,2,3,4",
    "0.5,0.5,0.5", "64x48", "4.9e-324", "1e-400", "1e999", "nan", "x.png", "in.ply" };
  std::vector<std::string> args{ "vtkshade" };
  for (int k = static_cast<int>(in.Int(0, 12)); k > 0; --k)
  {
    std::string a = in.OneIn(2)
      ? std::string(words[in.Int(0, sizeof(words) / sizeof(words[0]) - 1)])
      : in.Text(24);
    if (a == "-h" || a == "--help")
    {
      a = "-x"; // --help prints the usage and exits the process
    }
    args.push_back(a);
  }
  std::vector<char*> argv;
  for (std::string& a : args)
  {
    argv.push_back(&a[0]);
  }
  argv.push_back(nullptr);
  try
  {
    const vtkshade::Options o =
      vtkshade::ParseArguments(static_cast<int>(args.size()), argv.data());
    VTKSHADING_FUZZ_CHECK(o.Width > 0 && o.Height > 0 && o.AOSamples >= 0, "sizes and counts");
    const double numbers[] = { o.Ambient[0], o.Ambient[1], o.Ambient[2], o.Specular,
      o.SpecularPower, o.Azimuth, o.Elevation, o.Zoom };
    for (const double v : numbers)
    {
      VTKSHADING_FUZZ_CHECK(std::isfinite(v), "finite options");
    }
    for (const vtkshade::Light& l : o.Lights)
    {
      VTKSHADING_FUZZ_CHECK(std::isfinite(l.Intensity) && std::isfinite(l.Position[0]) &&
          std::isfinite(l.Position[1]) && std::isfinite(l.Position[2]),
        "finite lights");
    }
  }
  catch (const vtkshade::Failure& f)
  {
    CheckMessage(f.Message);
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Log();
  Input in(data, size);
  switch (in.Int(0, 3))
  {
    case 0:
    case 1:
      FromFile(in);
      break;
    case 2:
      FromDataSet(in);
      break;
    default:
      FromCommandLine(in);
      break;
  }
  return 0;
}
