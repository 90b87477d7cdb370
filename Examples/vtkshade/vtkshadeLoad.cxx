// SPDX-License-Identifier: BSD-3-Clause
// See vtkshadeLoad.h.
#include "vtkshadeLoad.h"

#include "vtkshadeErrors.h"
#include "vtkshadeOFF.h"
#include "vtkshadeValidate.h"

#include "vtkAlgorithm.h"
#include "vtkCompositeDataGeometryFilter.h"
#include "vtkDataObject.h"
#include "vtkGLTFReader.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkGeometryFilter.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLReader.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <vtksys/SystemTools.hxx>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <limits>
#include <vector>

namespace vtkshade
{
namespace
{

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

// Fails unless path names a non-empty file that can be opened.
void CheckFile(const std::string& path)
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
}

// Runs a Reader on path. With Check, a file the reader does not recognize (CanReadFile) fails
// with what + ": " + notA.
template <class Reader, bool Check = false>
vtkSmartPointer<vtkDataObject> Read(const std::string& path, CapturingOutputWindow* log,
  const std::string& what, const char* notA = nullptr)
{
  vtkNew<Reader> r;
  r->SetFileName(path.c_str());
  if constexpr (Check)
  {
    if (!r->CanReadFile(path.c_str()))
    {
      Fail(what + ": " + notA);
    }
  }
  UpdateOrFail(r, log, what);
  return r->GetOutputDataObject(0);
}

// A readable name for path whose extension is in lower case, for readers that compare it case
// by case (vtkGLTFReader: ".glb" and ".gltf"): a temporary folder with a link to path under its
// name with the extension lowered, and links to the files beside it (a glTF's buffers and
// images are relative to it). Removed by the destructor; Name() is path itself when no link is
// needed or it cannot be made.
class LowerCaseExtension
{
public:
  LowerCaseExtension(const std::string& path, const std::string& ext)
    : Path(path)
  {
    const auto dot = path.find_last_of('.');
    if (ext.empty() || path.compare(dot, std::string::npos, ext) == 0)
    {
      return; // already lower case
    }
    char tmpl[] = "/tmp/vtkshade-XXXXXX";
    char* absolute = realpath(path.c_str(), nullptr);
    if (!absolute || !mkdtemp(tmpl))
    {
      std::free(absolute);
      return;
    }
    this->Folder = tmpl;
    const std::string target(absolute);
    std::free(absolute);
    const auto slash = target.find_last_of('/');
    const std::string dir = target.substr(0, slash);
    const std::string base = target.substr(slash + 1);
    const std::string link = base.substr(0, base.find_last_of('.')) + ext;
    this->Add(target, link);
    if (DIR* d = opendir(dir.c_str()))
    {
      while (const dirent* e = readdir(d))
      {
        const std::string name = e->d_name;
        if (name != "." && name != ".." && name != link && name != base)
        {
          this->Add(dir + "/" + name, name);
        }
      }
      closedir(d);
    }
    this->Path = this->Folder + "/" + link;
  }
  ~LowerCaseExtension()
  {
    for (const std::string& link : this->Links)
    {
      unlink(link.c_str());
    }
    if (!this->Folder.empty())
    {
      rmdir(this->Folder.c_str());
    }
  }
  LowerCaseExtension(const LowerCaseExtension&) = delete;
  LowerCaseExtension& operator=(const LowerCaseExtension&) = delete;
  const std::string& Name() const { return this->Path; }

private:
  void Add(const std::string& target, const std::string& name)
  {
    const std::string link = this->Folder + "/" + name;
    if (symlink(target.c_str(), link.c_str()) == 0)
    {
      this->Links.push_back(link);
    }
  }
  std::string Path;
  std::string Folder;
  std::vector<std::string> Links;
};

// Fails on a binary STL whose header claims more triangles than the file holds: vtkSTLReader
// (VTK 9.1) sizes its arrays by the larger of the header's count and the file's length, so a
// corrupt 84-byte file could ask for 4e9 triangles (about 200 GB) before reading a single one.
// An ASCII STL (as vtksys classifies it, like the reader does) is not affected.
void CheckBinarySTL(const std::string& path, const std::string& what)
{
  if (vtksys::SystemTools::DetectFileType(path.c_str()) == vtksys::SystemTools::FileTypeText)
  {
    return;
  }
  const unsigned long length = vtksys::SystemTools::FileLength(path);
  unsigned char count[4] = { 0, 0, 0, 0 };
  FILE* f = std::fopen(path.c_str(), "rb");
  const bool header = f && std::fseek(f, 80, SEEK_SET) == 0 && std::fread(count, 1, 4, f) == 4;
  if (f)
  {
    std::fclose(f);
  }
  if (!header)
  {
    Fail(what + ": a binary STL needs an 84-byte header, the file has " + std::to_string(length) +
      " bytes");
  }
  const unsigned long claimed = static_cast<unsigned long>(count[0]) |
    (static_cast<unsigned long>(count[1]) << 8) | (static_cast<unsigned long>(count[2]) << 16) |
    (static_cast<unsigned long>(count[3]) << 24);
  const unsigned long held = (length - 84) / 50;
  if (claimed > held)
  {
    Fail(what + ": truncated binary STL (its header claims " + std::to_string(claimed) +
      " triangles, the file holds " + std::to_string(held) + ")");
  }
}

// Reads path with the reader its extension ext names.
vtkSmartPointer<vtkDataObject> ReadData(
  const std::string& path, const std::string& ext, CapturingOutputWindow* log)
{
  const std::string what = "cannot read '" + path + "'";
  vtkSmartPointer<vtkDataObject> data;
  if (ext == ".ply")
  {
    data = Read<vtkPLYReader, true>(path, log, what, "not a PLY file");
  }
  else if (ext == ".obj")
  {
    data = Read<vtkOBJReader>(path, log, what);
  }
  else if (ext == ".stl")
  {
    CheckBinarySTL(path, what);
    data = Read<vtkSTLReader>(path, log, what);
  }
  else if (ext == ".off")
  {
    data = ReadOFF(path);
  }
  else if (ext == ".vtp")
  {
    data = Read<vtkXMLPolyDataReader, true>(path, log, what, "not a VTK XML poly data (.vtp) file");
  }
  else if (ext == ".vtu")
  {
    data = Read<vtkXMLUnstructuredGridReader, true>(
      path, log, what, "not a VTK XML unstructured grid (.vtu) file");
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
    const LowerCaseExtension name(path, ext);
    data = Read<vtkGLTFReader>(name.Name(), log, what);
  }
  else
  {
    Fail("unsupported file type '" + (ext.empty() ? path : ext) +
      "' (.ply .obj .stl .off .vtp .vtu .vtk .gltf .glb)");
  }
  if (!data)
  {
    Fail(what + ": the reader produced no data");
  }
  return data;
}

} // namespace

vtkSmartPointer<vtkPolyData> SurfaceOf(
  vtkDataObject* data, const std::string& what, CapturingOutputWindow* log)
{
  ValidateDataSet(data, what);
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
    UpdateOrFail(surface, log, what + ": cannot extract its surface");
    poly = vtkPolyData::SafeDownCast(surface->GetOutputDataObject(0));
  }
  if (!poly || poly->GetNumberOfPoints() == 0)
  {
    Fail(what + ": no points (empty or not a valid mesh file)");
  }
  ValidateDataSet(poly, what);
  return poly;
}

namespace
{

// Reads a mesh file as poly data (surfaces of volumetric data sets, composite data combined).
vtkSmartPointer<vtkPolyData> Load(const std::string& path, CapturingOutputWindow* log)
{
  CheckFile(path);
  const std::string ext = Extension(path);
  vtkSmartPointer<vtkDataObject> data;
  try
  {
    data = ReadData(path, ext, log);
  }
  catch (const std::exception& e)
  {
    // A library under a reader throws (jsoncpp under vtkGLTFReader on malformed JSON, std::
    // bad_alloc): one error line, not std::terminate.
    Fail("cannot read '" + path + "': the reader failed: " + e.what());
  }
  return SurfaceOf(data, "cannot read '" + path + "'", log);
}

// The child of LoadIsolated: Load()s path and writes "D" and the poly data (binary legacy
// format), or "E" and the failure's message, to fd; exits 0, or 3 when the pipe breaks.
[[noreturn]] void LoadInChild(const std::string& path, CapturingOutputWindow* log, int fd)
{
  const int null = open("/dev/null", O_WRONLY);
  if (null >= 0)
  {
    dup2(null, STDERR_FILENO);
  }
  std::string payload;
  try
  {
    payload = "D" + ToPayload(Load(path, log));
  }
  catch (const Failure& f)
  {
    payload = "E" + f.Message;
  }
  const char* p = payload.data();
  size_t left = payload.size();
  while (left > 0)
  {
    const ssize_t n = write(fd, p, left);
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
  close(fd);
  _exit(0);
}

// Everything that comes through fd until the writer closes it.
std::string ReadAll(int fd)
{
  std::string data;
  std::vector<char> buffer(1 << 16);
  while (true)
  {
    const ssize_t n = read(fd, buffer.data(), buffer.size());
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
  return data;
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
    LoadInChild(path, log, fds[1]);
  }
  close(fds[1]);
  const std::string data = ReadAll(fds[0]);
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
  return FromPayload(data.substr(1), "cannot read '" + path + "'", log);
}

} // namespace

std::string ToPayload(vtkPolyData* poly)
{
  vtkNew<vtkPolyDataWriter> writer;
  writer->SetInputData(poly);
  writer->SetFileTypeToBinary();
  writer->WriteToOutputStringOn();
  writer->Write();
  return writer->GetOutputStdString();
}

vtkSmartPointer<vtkPolyData> FromPayload(
  const std::string& payload, const std::string& what, CapturingOutputWindow* log)
{
  if (payload.size() > static_cast<size_t>(std::numeric_limits<int>::max()))
  {
    Fail(what + ": the mesh is too large to pass between processes");
  }
  vtkNew<vtkPolyDataReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetBinaryInputString(payload.data(), static_cast<int>(payload.size()));
  UpdateOrFail(reader, log, what);
  vtkSmartPointer<vtkPolyData> poly = reader->GetOutput();
  if (!poly)
  {
    Fail(what + ": the reader produced no data");
  }
  ValidateDataSet(poly, what);
  return poly;
}

vtkSmartPointer<vtkPolyData> Triangulated(
  vtkPolyData* input, const std::string& path, CapturingOutputWindow* log)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(input);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  UpdateOrFail(triangles, log, "cannot triangulate '" + path + "'");
  vtkSmartPointer<vtkPolyData> surface = triangles->GetOutput();
  if (surface->GetNumberOfPolys() == 0)
  {
    Fail("'" + path + "' has no polygons (" + std::to_string(input->GetNumberOfPoints()) +
      " points, " + std::to_string(input->GetNumberOfCells()) + " cells, none of them faces)");
  }
  return surface;
}

vtkSmartPointer<vtkPolyData> LoadSurface(const std::string& path, CapturingOutputWindow* log)
{
  return Triangulated(LoadIsolated(path, log), path, log);
}

} // namespace vtkshade
