// SPDX-License-Identifier: BSD-3-Clause
/**
 * vtkshading-study-check DIR: checks what `vtkshading-study` wrote into DIR.
 *
 * - results.csv: the expected columns, one well-formed row per configuration (enumerated text
 *   fields, `readback` float32 on GPU rows and float64 on CPU reference rows, finite numbers in
 * range, total_ms the sum of its parts), every frequency x weighting on every surface at three
 * levels or more, the falloff scene's effects, and the error (RMSE) of each analytic surface
 * falling strictly as tessellation rises for every frequency and weighting; `ao_samples` (0
 * without AO), and the AO sweep (effects "ao", 1 to 64 samples at every frequency) with its RMSE
 * at 64 samples below its RMSE at 1;
 * - report.md: the environment (OpenGL renderer, CPU), the verdict, the convergence slopes, the
 *   float-vs-double gap, one table row per CSV row;
 * - figure8.png: a readable PNG of 3 x N square tiles, each showing a shaded sphere;
 * - error_vs_time.png and ao_error_vs_time.png: readable PNG charts (several colours on a white
 *   background);
 * - normals_accuracy.md/csv: present and not empty.
 * Prints every failure and exits non-zero if there is any.
 */
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace
{
int Failures = 0;

void Fail(const std::string& msg)
{
  std::printf("FAIL: %s\n", msg.c_str());
  ++Failures;
}

std::vector<std::string> Split(const std::string& line)
{
  std::vector<std::string> f;
  std::stringstream s(line);
  std::string x;
  while (std::getline(s, x, ','))
  {
    f.push_back(x);
  }
  if (!line.empty() && line.back() == ',')
  {
    f.push_back("");
  }
  return f;
}

bool Number(const std::string& s, double& v)
{
  if (s.empty())
  {
    return false;
  }
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v);
}

std::string Slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Png
{
  int W = 0, H = 0;
  vtkSmartPointer<vtkImageData> Image;
};

bool ReadPng(const std::string& path, Png& png)
{
  vtkNew<vtkPNGReader> r;
  if (!r->CanReadFile(path.c_str()))
  {
    Fail(path + " is not a readable PNG");
    return false;
  }
  r->SetFileName(path.c_str());
  r->Update();
  png.Image = r->GetOutput();
  int dims[3];
  png.Image->GetDimensions(dims);
  png.W = dims[0];
  png.H = dims[1];
  if (png.W <= 0 || png.H <= 0 || png.Image->GetNumberOfScalarComponents() < 3 ||
    png.Image->GetScalarType() != VTK_UNSIGNED_CHAR)
  {
    Fail(path + ": unexpected image format");
    return false;
  }
  return true;
}

const unsigned char* Px(const Png& p, int i, int j)
{
  return static_cast<unsigned char*>(p.Image->GetScalarPointer(i, j, 0));
}

/// The AO sweep: 1 to 64 samples at every frequency, the RMSE at 64 below the RMSE at 1.
void CheckAOSweep(const std::map<std::string, std::map<int, double>>& sweep)
{
  for (const char* f : { "face", "vertex", "fragment" })
  {
    const auto it = sweep.find(f);
    for (int n : { 1, 2, 4, 8, 16, 32, 64 })
    {
      if (it == sweep.end() || !it->second.count(n))
      {
        Fail(std::string("AO sweep: no ") + f + " row at " + std::to_string(n) + " samples");
      }
    }
    if (it != sweep.end() && it->second.count(1) && it->second.count(64) &&
      !(it->second.at(64) < it->second.at(1)))
    {
      Fail(std::string("AO sweep ") + f + ": RMSE " + std::to_string(it->second.at(64)) +
        " at 64 samples is not below " + std::to_string(it->second.at(1)) + " at 1");
    }
  }
}

// (surface, renderer, frequency, weighting, precision, effects) -> (triangles, rmse)
using Key =
  std::tuple<std::string, std::string, std::string, std::string, std::string, std::string>;

/// What CheckCsv gathers from the rows.
struct CsvState
{
  std::map<Key, std::map<long long, double>> Curves;
  std::set<std::string> FalloffEffects;                 ///< of the CPU reference's falloff rows
  std::map<std::string, std::map<int, double>> AOSweep; ///< frequency -> AO samples -> rmse
};

/// Maps the header's columns; fails (and returns false) where a required one is missing.
bool ReadHeader(const std::vector<std::string>& header, std::map<std::string, size_t>& col)
{
  const std::vector<std::string> required = { "surface", "renderer", "frequency", "weighting",
    "precision", "readback", "triangles", "effects", "reference", "rmse", "max_abs",
    "rmse_interior", "max_interior", "rmse_silhouette", "max_silhouette", "interior_px",
    "silhouette_px", "normals_ms", "bvh_ms", "rays_ms", "draw_ms", "total_ms", "ao_samples", "rays",
    "ao_rays" };
  for (size_t k = 0; k < header.size(); ++k)
  {
    col[header[k]] = k;
  }
  for (const std::string& c : required)
  {
    if (!col.count(c))
    {
      Fail("results.csv has no column '" + c + "'");
    }
  }
  return Failures == 0;
}

/// The configurations every study has and the falling error of the analytic surfaces; returns
/// the number of falling curves checked.
int CheckCoverage(const CsvState& state)
{
  const std::map<Key, std::map<long long, double>>& curves = state.Curves;
  const std::set<std::string> analytic = { "sphere", "torus", "ellipsoid" };
  // Every frequency x weighting on every surface at >= 3 levels (GPU, float, no effects).
  for (const char* s : { "sphere", "torus", "ellipsoid", "bunny" })
  {
    for (const char* fq : { "face", "vertex", "fragment" })
    {
      for (const char* w : { "uniform", "area", "angle", "max" })
      {
        const std::string wt = std::string(fq) == "face" ? "face" : w;
        const auto it = curves.find(Key(s, "gpu-pass", fq, wt, "float", "none"));
        if (it == curves.end() || it->second.size() < 3)
        {
          Fail(std::string(s) + " " + fq + "/" + wt + ": fewer than 3 tessellation levels");
        }
      }
    }
  }
  for (const char* e : { "none", "shadows", "shadows+ao" })
  {
    if (!state.FalloffEffects.count(e))
    {
      Fail(std::string("falloff scene: no CPU reference rows with effects ") + e);
    }
  }
  CheckAOSweep(state.AOSweep);
  // The error falls as tessellation rises, for each analytic surface and frequency.
  int checked = 0;
  for (const auto& c : curves)
  {
    if (!analytic.count(std::get<0>(c.first)) || std::get<1>(c.first) != "gpu-pass" ||
      std::get<4>(c.first) != "float" || c.second.size() < 2)
    {
      continue;
    }
    ++checked;
    double previous = 2.0;
    long long previousTris = 0;
    for (const auto& level : c.second)
    {
      if (!(level.second < previous))
      {
        Fail(std::get<0>(c.first) + " " + std::get<2>(c.first) + "/" + std::get<3>(c.first) +
          ": RMSE " + std::to_string(level.second) + " at " + std::to_string(level.first) +
          " triangles is not below " + std::to_string(previous) + " at " +
          std::to_string(previousTris));
      }
      previous = level.second;
      previousTris = level.first;
    }
  }
  if (checked < 27)
  {
    Fail("only " + std::to_string(checked) + " analytic error curves to check (27 expected)");
  }
  return checked;
}

void CheckCsv(const std::string& dir, size_t& rowsOut)
{
  std::ifstream in(dir + "/results.csv");
  std::string line;
  if (!std::getline(in, line))
  {
    Fail("results.csv missing or empty");
    return;
  }
  const std::vector<std::string> header = Split(line);
  std::map<std::string, size_t> col;
  if (!ReadHeader(header, col))
  {
    return;
  }
  const std::set<std::string> renderers = { "gpu-pass", "cpu-reference" };
  const std::set<std::string> frequencies = { "face", "vertex", "fragment" };
  const std::set<std::string> weightings = { "face", "uniform", "area", "angle", "max" };
  const std::set<std::string> effects = { "none", "shadows", "shadows+ao", "ao" };
  CsvState state;
  size_t rows = 0;
  int lineNo = 1;
  while (std::getline(in, line))
  {
    ++lineNo;
    if (line.empty())
    {
      continue;
    }
    ++rows;
    const std::vector<std::string> f = Split(line);
    const std::string where = "results.csv line " + std::to_string(lineNo);
    if (f.size() != header.size())
    {
      Fail(where + ": " + std::to_string(f.size()) + " fields, header has " +
        std::to_string(header.size()));
      continue;
    }
    auto get = [&](const char* c) { return f[col[c]]; };
    auto num = [&](const char* c, double lo, double hi)
    {
      double v = 0.0;
      if (!Number(get(c), v) || v < lo || v > hi)
      {
        Fail(where + ": " + c + " = '" + get(c) + "' is not a number in range");
      }
      return v;
    };
    if (!renderers.count(get("renderer")) || !frequencies.count(get("frequency")) ||
      !weightings.count(get("weighting")) || !effects.count(get("effects")) ||
      get("surface").empty() || get("precision").empty() || get("reference").empty())
    {
      Fail(where + ": unexpected text field");
      continue;
    }
    // GPU rows are read back in float (RGBA32F), the CPU reference's images are double.
    const std::string readback = get("renderer") == "gpu-pass" ? "float32" : "float64";
    if (get("readback") != readback)
    {
      Fail(where + ": readback '" + get("readback") + "', expected '" + readback + "'");
    }
    if ((get("frequency") == "face") != (get("weighting") == "face"))
    {
      Fail(where + ": Face frequency goes with weighting 'face' and only it");
    }
    const double tris = num("triangles", 1.0, 1e9);
    const double rmse = num("rmse", 0.0, 1.0);
    num("max_abs", rmse, 1.0);
    num("rmse_interior", 0.0, 1.0);
    num("max_interior", 0.0, 1.0);
    num("rmse_silhouette", 0.0, 1.0);
    num("max_silhouette", 0.0, 1.0);
    const double interior = num("interior_px", 1.0, 1e8);
    num("silhouette_px", 0.0, 1e8);
    (void)interior;
    double sum = 0.0;
    for (const char* t : { "normals_ms", "bvh_ms", "rays_ms", "draw_ms" })
    {
      sum += num(t, 0.0, 1e7);
    }
    const double total = num("total_ms", 0.0, 1e7);
    if (std::abs(total - sum) > 1e-3 * (1.0 + sum))
    {
      Fail(where + ": total_ms is not the sum of its parts");
    }
    if (get("renderer") == "gpu-pass" && !(num("draw_ms", 0.0, 1e7) > 0.0))
    {
      Fail(where + ": a GPU row without draw time");
    }
    if (get("renderer") == "cpu-reference" && !(num("rays_ms", 0.0, 1e7) > 0.0))
    {
      Fail(where + ": a CPU row without ray time");
    }
    const double ao = num("ao_samples", 0.0, 1e6);
    num("rays", 0.0, 1e12);
    const double aoRays = num("ao_rays", 0.0, 1e12);
    const bool withAO = get("effects") == "ao" || get("effects") == "shadows+ao";
    if (withAO != (ao > 0.0))
    {
      Fail(where + ": ao_samples " + get("ao_samples") + " with effects " + get("effects"));
    }
    if (get("effects") == "ao" && get("surface") == "falloff" && get("renderer") == "gpu-pass")
    {
      state.AOSweep[get("frequency")][static_cast<int>(ao)] = rmse;
      if (!(aoRays > 0.0))
      {
        Fail(where + ": an AO sweep row without AO rays");
      }
    }
    if (get("surface") == "falloff" && get("renderer") == "cpu-reference")
    {
      state.FalloffEffects.insert(get("effects"));
    }
    state.Curves[Key(get("surface"), get("renderer"), get("frequency"), get("weighting"),
      get("precision"), get("effects"))][static_cast<long long>(tris)] = rmse;
  }
  rowsOut = rows;
  const int checked = CheckCoverage(state);
  std::printf("results.csv: %zu rows, %d falling error curves checked\n", rows, checked);
}

void CheckReport(const std::string& dir, size_t csvRows)
{
  const std::string md = Slurp(dir + "/report.md");
  if (md.empty())
  {
    Fail("report.md missing or empty");
    return;
  }
  for (const char* s :
    { "OpenGL renderer: ", "CPU: ", "## Verdict", "| surface | renderer |", "# Vertex normals",
      "8-bit floor", "| readback |", "## Convergence with tessellation", "float-vs-double gap" })
  {
    if (md.find(s) == std::string::npos)
    {
      Fail(std::string("report.md lacks '") + s + "'");
    }
  }
  if (md.find("OpenGL renderer: unknown") != std::string::npos ||
    md.find("CPU: unknown") != std::string::npos)
  {
    Fail("report.md: the OpenGL renderer or the CPU model is unknown");
  }
  const size_t v = md.find("## Verdict");
  if (v != std::string::npos)
  {
    const std::string verdict = md.substr(v, md.find("## Method", v) - v);
    if (verdict.find("AO at ") == std::string::npos)
    {
      Fail("report.md: the verdict has no AO sweep line");
    }
    if (verdict.find("reaches") == std::string::npos ||
      verdict.find("% of its time") == std::string::npos &&
        verdict.find("never reaches") == std::string::npos)
    {
      Fail("report.md: the verdict compares no frequencies");
    }
  }
  // One table row per configuration: lines "| surface | gpu-pass|cpu-reference | ...".
  std::istringstream s(md);
  std::string line;
  size_t rows = 0;
  while (std::getline(s, line))
  {
    if (line.find(" | gpu-pass | ") != std::string::npos ||
      line.find(" | cpu-reference | ") != std::string::npos)
    {
      ++rows;
    }
  }
  if (rows != csvRows)
  {
    Fail("report.md has " + std::to_string(rows) + " table rows, results.csv " +
      std::to_string(csvRows));
  }
}

void CheckFigure8(const std::string& dir)
{
  Png p;
  if (!ReadPng(dir + "/figure8.png", p))
  {
    return;
  }
  const int tile = p.W / 3;
  if (tile < 64 || p.W != 3 * tile || p.H % tile != 0 || p.H / tile < 2)
  {
    Fail("figure8.png: " + std::to_string(p.W) + "x" + std::to_string(p.H) +
      " is not a grid of 3 x N square tiles");
    return;
  }
  for (int r = 0; r < p.H / tile; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      long lit = 0;
      std::set<int> colours;
      for (int j = r * tile; j < (r + 1) * tile; ++j)
      {
        for (int i = c * tile; i < (c + 1) * tile; ++i)
        {
          const unsigned char* x = Px(p, i, j);
          if (x[0] | x[1] | x[2])
          {
            ++lit;
          }
          colours.insert((x[0] << 16) | (x[1] << 8) | x[2]);
        }
      }
      if (lit < tile * tile / 10 || colours.size() < 8)
      {
        Fail("figure8.png: tile (" + std::to_string(c) + ", " + std::to_string(r) +
          ") shows no shaded sphere");
      }
    }
  }
}

void CheckPlot(const std::string& dir, const std::string& name)
{
  Png p;
  if (!ReadPng(dir + "/" + name, p))
  {
    return;
  }
  if (p.W < 400 || p.H < 300)
  {
    Fail(name + " is too small");
    return;
  }
  long white = 0;
  std::set<int> colours;
  for (int j = 0; j < p.H; ++j)
  {
    for (int i = 0; i < p.W; ++i)
    {
      const unsigned char* x = Px(p, i, j);
      white += x[0] == 255 && x[1] == 255 && x[2] == 255;
      colours.insert((x[0] << 16) | (x[1] << 8) | x[2]);
    }
  }
  if (white < static_cast<long>(p.W) * p.H / 2 || colours.size() < 6)
  {
    Fail(name + " does not look like a chart on white");
  }
}
}

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  size_t rows = 0;
  CheckCsv(dir, rows);
  CheckReport(dir, rows);
  CheckFigure8(dir);
  CheckPlot(dir, "error_vs_time.png");
  CheckPlot(dir, "ao_error_vs_time.png");
  for (const char* f : { "normals_accuracy.md", "normals_accuracy.csv" })
  {
    if (Slurp(dir + "/" + f).size() < 100)
    {
      Fail(std::string(f) + " missing or empty");
    }
  }
  std::printf("%s: %d failure(s)\n", dir.c_str(), Failures);
  return Failures ? 1 : 0;
}
