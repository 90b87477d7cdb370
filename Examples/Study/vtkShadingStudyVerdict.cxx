// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingStudyVerdict.h"

#include "vtkShadingStudyMetrics.h"
#include "vtkShadingStudyScenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace vtkShadingStudy
{

const Row* Find(const std::vector<Row>& rows, const std::string& surface,
  const std::string& frequency, const std::string& weighting, long long tris)
{
  for (const Row& r : rows)
  {
    if (r.Surface == surface && r.Frequency == frequency && r.Weighting == weighting &&
      r.Triangles == tris && r.Renderer == "gpu-pass" && r.Precision == "float" &&
      r.Effects == "none")
    {
      return &r;
    }
  }
  return nullptr;
}

std::vector<const Row*> Curve(const std::vector<Row>& rows, const std::string& surface,
  const std::string& frequency, const std::string& weighting)
{
  std::vector<const Row*> c;
  for (const Row& r : rows)
  {
    if (r.Surface == surface && r.Frequency == frequency && r.Weighting == weighting &&
      r.Renderer == "gpu-pass" && r.Precision == "float" && r.Effects == "none")
    {
      c.push_back(&r);
    }
  }
  std::sort(
    c.begin(), c.end(), [](const Row* a, const Row* b) { return a->Triangles < b->Triangles; });
  return c;
}

std::vector<const Row*> AOSweep(const std::vector<Row>& rows, const std::string& frequency)
{
  std::vector<const Row*> c;
  for (const Row& r : rows)
  {
    if (r.Surface == "falloff" && r.Renderer == "gpu-pass" && r.Effects == "ao" &&
      r.Frequency == frequency)
    {
      c.push_back(&r);
    }
  }
  std::sort(
    c.begin(), c.end(), [](const Row* a, const Row* b) { return a->AOSamples < b->AOSamples; });
  return c;
}

std::vector<const Row*> Pareto(std::vector<const Row*> rows)
{
  std::sort(rows.begin(), rows.end(),
    [](const Row* a, const Row* b)
    { return a->TotalMs() < b->TotalMs() || (a->TotalMs() == b->TotalMs() && a->RMSE < b->RMSE); });
  std::vector<const Row*> front;
  double best = 1e300;
  for (const Row* r : rows)
  {
    // A slower row joins only if it is more accurate by more than its read-back's rounding floor:
    // rows tied at the floor (rounding, not shading, tells them apart) do not.
    if (r->RMSE < best - ReadbackFloor(r->Readback))
    {
      front.push_back(r);
      best = r->RMSE;
    }
  }
  return front;
}

std::string WeightingFor(const std::string& frequency)
{
  return frequency == "face" ? "face" : "area";
}

namespace
{
/// "Vertex at N triangles reaches Fragment's error at M triangles for X% of its time": the finest
/// level of `b` whose error some level of `a` reaches, and the cheapest such level of `a`.
std::string Reach(const std::vector<Row>& rows, const std::string& surface, const std::string& a,
  const std::string& b)
{
  const std::vector<const Row*> ca = Curve(rows, surface, a, WeightingFor(a));
  const std::vector<const Row*> cb = Curve(rows, surface, b, WeightingFor(b));
  if (ca.empty() || cb.empty())
  {
    return surface + ": no data.";
  }
  const Row* bestA = nullptr;
  const Row* bestB = nullptr;
  for (const Row* rb : cb)
  {
    if (rb->RMSE < 2.0 * ReadbackFloor(rb->Readback))
    {
      continue; // within a factor 2 of the read-back's floor: rounding, not shading, decides
    }
    const Row* cheapest = nullptr;
    for (const Row* ra : ca)
    {
      if (ra->RMSE <= rb->RMSE && (!cheapest || ra->TotalMs() < cheapest->TotalMs()))
      {
        cheapest = ra;
      }
    }
    if (cheapest)
    {
      bestA = cheapest;
      bestB = rb;
    }
  }
  char s[768];
  if (!bestA)
  {
    std::snprintf(s, sizeof(s),
      "%s: %s never reaches a %s error above twice the read-back floor (coarsest: RMSE %.3g at "
      "%lld "
      "triangles) in the measured range; its best is RMSE %.3g at %lld triangles.",
      surface.c_str(), a.c_str(), b.c_str(), cb.front()->RMSE, cb.front()->Triangles,
      ca.back()->RMSE, ca.back()->Triangles);
    return s;
  }
  std::snprintf(s, sizeof(s),
    "%s: %s at %lld triangles (RMSE %.3g, %.2f ms) reaches %s's error at %lld triangles "
    "(RMSE %.3g, %.2f ms) for %.0f%% of its time; that is the finest %s level above twice the "
    "read-back floor it matches (%s goes down to RMSE %.3g at %lld triangles, %s to %.3g).",
    surface.c_str(), a.c_str(), bestA->Triangles, bestA->RMSE, bestA->TotalMs(), b.c_str(),
    bestB->Triangles, bestB->RMSE, bestB->TotalMs(), 100.0 * bestA->TotalMs() / bestB->TotalMs(),
    b.c_str(), b.c_str(), cb.back()->RMSE, cb.back()->Triangles, a.c_str(), ca.back()->RMSE);
  return s;
}

/// The triangle count above which `a` costs more per frame than `b` (same weighting rules).
std::string Crossover(const std::vector<Row>& rows, const std::string& surface,
  const std::string& a, const std::string& b)
{
  const std::vector<const Row*> ca = Curve(rows, surface, a, WeightingFor(a));
  for (const Row* ra : ca)
  {
    const Row* rb = Find(rows, surface, b, WeightingFor(b), ra->Triangles);
    if (rb && ra->DrawMs > rb->DrawMs && ra->Triangles >= 10000)
    {
      char s[512];
      std::snprintf(s, sizeof(s),
        "%s: from %lld triangles on, %s draws slower than %s (%.2f against %.2f ms a frame): "
        "per-vertex shading then costs more than per-pixel shading at %dx%d.",
        surface.c_str(), ra->Triangles, a.c_str(), b.c_str(), ra->DrawMs, rb->DrawMs, kImageSize,
        kImageSize);
      return s;
    }
  }
  return surface + ": " + a + " draws no slower than " + b + " at any measured level.";
}

/// The largest triangle count of the rows that `keep` accepts (0 for none).
template <typename Keep>
long long FinestTriangles(const std::vector<Row>& rows, Keep keep)
{
  long long finest = 0;
  for (const Row& r : rows)
  {
    if (keep(r))
    {
      finest = std::max(finest, r.Triangles);
    }
  }
  return finest;
}

/// The Pareto front of each surface: which frequencies it holds.
void ParetoLines(
  std::ostringstream& v, const std::vector<Row>& rows, const std::vector<std::string>& surfaces)
{
  for (const std::string& s : surfaces)
  {
    std::vector<const Row*> all;
    for (const Row& r : rows)
    {
      if (r.Surface == s && r.Effects == "none" && r.Renderer == "gpu-pass")
      {
        all.push_back(&r);
      }
    }
    const std::vector<const Row*> front = Pareto(all);
    std::map<std::string, int> count;
    for (const Row* r : front)
    {
      ++count[r->Frequency];
    }
    if (front.empty())
    {
      continue;
    }
    v << "- " << s << ": the Pareto front (GPU, every weighting) has " << front.size()
      << " configurations: " << count["face"] << " face, " << count["vertex"] << " vertex, "
      << count["fragment"] << " fragment; the most accurate is " << front.back()->Frequency << "/"
      << front.back()->Weighting << " at " << front.back()->Triangles << " triangles (RMSE "
      << Fmt("%.4f", front.back()->RMSE) << ", " << Fmt("%.2f", front.back()->TotalMs())
      << " ms).\n";
  }
}

/// The best weighting per surface for Vertex and Fragment, at the finest level whose
/// area-weighted interior error is still at least 3 times its read-back floor (finer levels are
/// all at the floor).
void WeightingLines(
  std::ostringstream& v, const std::vector<Row>& rows, const std::vector<std::string>& surfaces)
{
  for (const std::string& s : surfaces)
  {
    for (const char* f : { "vertex", "fragment" })
    {
      long long finest = 0;
      for (const Row* r : Curve(rows, s, f, "area"))
      {
        if (!finest || r->InteriorRMSE >= 3.0 * ReadbackFloor(r->Readback))
        {
          finest = r->Triangles;
        }
      }
      const Row* best = nullptr;
      const Row* worst = nullptr;
      for (int w : Weightings())
      {
        const Row* r = Find(rows, s, f, WeightingName(w), finest);
        if (r && (!best || r->InteriorRMSE < best->InteriorRMSE))
        {
          best = r;
        }
        if (r && (!worst || r->InteriorRMSE > worst->InteriorRMSE))
        {
          worst = r;
        }
      }
      if (best && worst)
      {
        v << "- " << s << ", " << f << " at " << finest << " triangles: best weighting "
          << best->Weighting << " (interior RMSE " << Fmt("%.5f", best->InteriorRMSE) << "), worst "
          << worst->Weighting << " (" << Fmt("%.5f", worst->InteriorRMSE) << ").\n";
      }
    }
  }
}

/// Float against double (sphere, Fragment, area weighting, finest level with all three).
void PrecisionLine(std::ostringstream& v, const std::vector<Row>& rows)
{
  const long long finest = FinestTriangles(
    rows, [](const Row& r) { return r.Surface == "sphere" && r.Precision == "double-points"; });
  const Row* gpu = Find(rows, "sphere", "fragment", "area", finest);
  const Row* cpu = nullptr;
  const Row* dp = nullptr;
  for (const Row& r : rows)
  {
    if (r.Surface == "sphere" && r.Triangles == finest && r.Frequency == "fragment")
    {
      if (r.Precision == "double" && r.Renderer == "cpu-reference")
      {
        cpu = &r;
      }
      if (r.Precision == "double-points")
      {
        dp = &r;
      }
    }
  }
  if (gpu && cpu && dp)
  {
    v << "- precision (sphere, fragment, " << finest << " triangles): GPU float (" << gpu->Readback
      << " read-back) RMSE " << Fmt("%.6f", gpu->RMSE) << " (interior "
      << Fmt("%.6f", gpu->InteriorRMSE) << "), CPU double " << Fmt("%.6f", cpu->RMSE)
      << " (interior " << Fmt("%.6f", cpu->InteriorRMSE) << "): the float-vs-double gap is "
      << Fmt("%+.2e", gpu->InteriorRMSE - cpu->InteriorRMSE) << " in interior RMSE (8-bit floor "
      << Fmt("%.5f", QuantisationFloor()) << "); normals from double points: RMSE "
      << Fmt("%.6f", dp->RMSE) << ", normals " << Fmt("%.2f", dp->NormalsMs) << " ms against "
      << Fmt("%.2f", gpu->NormalsMs) << " ms from float points.\n";
  }
  std::ostringstream gaps;
  for (const Row& r : rows)
  {
    const Row* g = r.Surface == "sphere" && r.Renderer == "cpu-reference" && r.Effects == "none"
      ? Find(rows, "sphere", "fragment", "area", r.Triangles)
      : nullptr;
    if (g)
    {
      gaps << (gaps.tellp() > 0 ? ", " : "") << r.Triangles << ": "
           << Fmt("%+.2e", g->InteriorRMSE - r.InteriorRMSE);
    }
  }
  if (gaps.tellp() > 0)
  {
    v << "- float-vs-double gap (sphere, fragment, area; GPU interior RMSE less CPU reference "
         "interior RMSE) by triangles: "
      << gaps.str() << ".\n";
  }
}

/// The AO sweep, per frequency: the smallest sample count within kAOFactor of the RMSE at the
/// largest count, its RMSE and frame time.
void AOLines(std::ostringstream& v, const std::vector<Row>& rows)
{
  for (const char* f : { "face", "vertex", "fragment" })
  {
    const std::vector<const Row*> c = AOSweep(rows, f);
    if (c.size() < 2)
    {
      continue;
    }
    const Row* last = c.back();
    const Row* pick = last;
    for (const Row* r : c)
    {
      if (r->RMSE <= kAOFactor * last->RMSE)
      {
        pick = r;
        break;
      }
    }
    v << "- AO sweep (GPU pass, " << f << ", " << pick->Triangles << " triangles, against "
      << pick->Reference << "): AO at " << pick->AOSamples << " samples reaches RMSE "
      << Fmt("%.5f", pick->RMSE) << " for " << Fmt("%.1f", pick->FrameMs()) << " ms a frame ("
      << Fmt("%.1f", pick->RaysMs) << " ms of " << pick->AORays << " AO rays); " << last->AOSamples
      << " samples: RMSE " << Fmt("%.5f", last->RMSE) << " for " << Fmt("%.1f", last->FrameMs())
      << " ms; 1 sample: RMSE " << Fmt("%.5f", c.front()->RMSE) << " for "
      << Fmt("%.1f", c.front()->FrameMs()) << " ms.\n";
  }
}

/// Shadows and AO (falloff scene, GPU pass and CPU reference, Fragment, finest level).
void FalloffLines(std::ostringstream& v, const std::vector<Row>& rows)
{
  const long long finest =
    FinestTriangles(rows, [](const Row& r) { return r.Surface == "falloff"; });
  const Row* e[3] = { nullptr, nullptr, nullptr };
  const Row* g[3] = { nullptr, nullptr, nullptr };
  for (const Row& r : rows)
  {
    if (r.Surface == "falloff" && r.Triangles == finest && r.Frequency == "fragment")
    {
      const int k = r.Effects == "none" ? 0 : (r.Effects == "shadows" ? 1 : 2);
      (r.Renderer == "cpu-reference" ? e : g)[k] = &r;
    }
  }
  if (g[0] && g[1] && g[2])
  {
    v << "- falloff scene (GPU pass, fragment, " << finest << " triangles): a frame is "
      << Fmt("%.1f", g[0]->DrawMs) << " ms without effects; with shadows "
      << Fmt("%.1f", g[1]->DrawMs) << " ms draw + " << Fmt("%.1f", g[1]->RaysMs)
      << " ms of rays (BVH " << Fmt("%.1f", g[1]->BVHMs) << " ms, once), RMSE "
      << Fmt("%.5f", g[1]->RMSE) << " (interior " << Fmt("%.5f", g[1]->InteriorRMSE)
      << ") against the exact shadows, " << g[1]->Rays << " rays a frame (primary + shadow); with "
      << "shadows and AO (" << g[2]->AOSamples << " samples) " << Fmt("%.1f", g[2]->DrawMs) << " + "
      << Fmt("%.1f", g[2]->RaysMs) << " ms, " << g[2]->Rays << " rays a frame (" << g[2]->AORays
      << " AO).\n";
  }
  if (e[0] && e[1] && e[2])
  {
    v << "- falloff scene (CPU reference, fragment, " << finest << " triangles): rays "
      << Fmt("%.1f", e[0]->RaysMs) << " ms without effects, " << Fmt("%.1f", e[1]->RaysMs)
      << " ms with shadows (" << Fmt("%.1f", e[1]->RaysMs / e[0]->RaysMs) << "x), "
      << Fmt("%.1f", e[2]->RaysMs) << " ms with shadows and AO ("
      << Fmt("%.1f", e[2]->RaysMs / e[0]->RaysMs) << "x); BVH " << Fmt("%.1f", e[0]->BVHMs)
      << " ms; RMSE against the analytic truth " << Fmt("%.5f", e[0]->RMSE) << " (interior "
      << Fmt("%.5f", e[0]->InteriorRMSE) << ") without and " << Fmt("%.5f", e[1]->RMSE)
      << " (interior " << Fmt("%.5f", e[1]->InteriorRMSE) << ") with exact shadows.\n";
  }
}
}

double ConvergenceSlope(const std::vector<const Row*>& series)
{
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const Row* r : series)
  {
    if (r->Triangles <= 0 || !(r->InteriorRMSE > 0.0))
    {
      continue;
    }
    const double x = std::log(double(r->Triangles)), y = std::log(r->InteriorRMSE);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double d = n * sxx - sx * sx;
  return n >= 2 && d > 0.0 ? (n * sxy - sx * sy) / d : std::nan("");
}

std::string ConvergenceTable(const std::vector<Row>& rows, const std::vector<std::string>& surfaces)
{
  std::ostringstream t;
  t << "Slope of log(interior RMSE) against log(triangles), GPU pass, every level (-1: second "
       "order in the edge length):\n\n"
    << "| surface | frequency | uniform | area | angle | max |\n|---|---|---:|---:|---:|---:|\n";
  for (const std::string& s : surfaces)
  {
    t << "| " << s << " | face | " << Fmt("%.2f", ConvergenceSlope(Curve(rows, s, "face", "face")))
      << " | | | |\n";
    for (const char* f : { "vertex", "fragment" })
    {
      t << "| " << s << " | " << f << " |";
      for (int w : Weightings())
      {
        t << " " << Fmt("%.2f", ConvergenceSlope(Curve(rows, s, f, WeightingName(w)))) << " |";
      }
      t << "\n";
    }
  }
  return t.str();
}

std::string Verdict(const std::vector<Row>& rows, const std::vector<std::string>& surfaces)
{
  std::ostringstream v;
  for (const std::string& s : surfaces)
  {
    v << "- " << Reach(rows, s, "vertex", "fragment") << "\n";
    v << "- " << Reach(rows, s, "face", "fragment") << "\n";
  }
  v << "- " << Crossover(rows, "sphere", "vertex", "fragment") << "\n";
  ParetoLines(v, rows, surfaces);
  WeightingLines(v, rows, surfaces);
  PrecisionLine(v, rows);
  FalloffLines(v, rows);
  AOLines(v, rows);
  return v.str();
}

} // namespace vtkShadingStudy
