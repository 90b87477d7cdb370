// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingStudyReport.h"

#include "vtkShadingStudyArguments.h"
#include "vtkShadingStudyMetrics.h"
#include "vtkShadingStudyScenes.h"
#include "vtkShadingStudyVerdict.h"

#include "vtkBlinnPhongPass.h"
#include "vtkVertexNormals.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

namespace vtkShadingStudy
{

namespace
{
bool WritePNG(vtkRenderWindow* win, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputConnection(grab->GetOutputPort());
  w->Write();
  return w->GetErrorCode() == 0;
}

/// What a time axis plots: total time (normals + BVH + rays + draw) or one frame (rays + draw).
using TimeOf = double (*)(const Row&);
double TotalTime(const Row& r)
{
  return r.TotalMs();
}
double FrameTime(const Row& r)
{
  return r.FrameMs();
}

// One plot of a time (`time`) against RMSE (log-log safe: both bounded below) for `rows`.
vtkPlot* AddSeries(vtkChartXY* chart, int type, const std::vector<const Row*>& rows,
  const std::string& name, TimeOf time)
{
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x, y;
  x->SetName("time (ms)");
  y->SetName(name.c_str());
  for (const Row* r : rows)
  {
    x->InsertNextValue(std::max(time(*r), 1e-3));
    y->InsertNextValue(std::max(r->RMSE, 1e-5));
  }
  table->AddColumn(x);
  table->AddColumn(y);
  vtkPlot* plot = chart->AddPlot(type);
  plot->SetInputData(table, 0, 1); // the plot keeps the table
  return plot;
}

/// A log-log chart of RMSE against time: one line per frequency (face, vertex, fragment:
/// `curves`, named `names`), and `extra` (if not empty) as black squares named `extraName`.
struct ErrorPlot
{
  std::string Title, XTitle, YTitle;
  TimeOf Time = TotalTime;
  std::vector<const Row*> Curves[3];
  std::string Names[3];
  std::vector<const Row*> Extra;
  std::string ExtraName;
};

/// The plot's three curves: `curve(frequency)`, named `name(frequency, curve)`.
template <class CurveOf, class NameOf>
void SetCurves(ErrorPlot& e, CurveOf curve, NameOf name)
{
  const char* freqs[3] = { "face", "vertex", "fragment" };
  for (int k = 0; k < 3; ++k)
  {
    e.Curves[k] = curve(freqs[k]);
    e.Names[k] = name(freqs[k], e.Curves[k]);
  }
}

void WriteErrorPlot(const ErrorPlot& e, const std::string& path)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(900, 600);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(e.Title);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  const unsigned char colors[3][3] = { { 200, 60, 40 }, { 40, 120, 200 }, { 40, 160, 60 } };
  for (int k = 0; k < 3; ++k)
  {
    vtkPlot* line = AddSeries(chart, vtkChart::LINE, e.Curves[k], e.Names[k], e.Time);
    line->SetColor(colors[k][0], colors[k][1], colors[k][2], 255);
    line->SetWidth(2.0);
    if (auto* pts = vtkPlotPoints::SafeDownCast(line))
    {
      pts->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      pts->SetMarkerSize(7.0);
    }
  }
  if (!e.Extra.empty())
  {
    vtkPlot* p = AddSeries(chart, vtkChart::POINTS, e.Extra, e.ExtraName, e.Time);
    p->SetColor(0, 0, 0, 255);
    if (auto* pts = vtkPlotPoints::SafeDownCast(p))
    {
      pts->SetMarkerStyle(vtkPlotPoints::SQUARE);
      pts->SetMarkerSize(12.0);
    }
  }
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  bottom->SetTitle(e.XTitle);
  bottom->SetLogScale(true);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  left->SetTitle(e.YTitle);
  left->SetLogScale(true);
  view->GetRenderWindow()->Render();
  WritePNG(view->GetRenderWindow(), path);
}

std::string CsvHeader()
{
  return "surface,renderer,frequency,weighting,precision,readback,triangles,effects,reference,rmse,"
         "max_abs,"
         "rmse_interior,max_interior,rmse_silhouette,max_silhouette,interior_px,silhouette_px,"
         "normals_ms,bvh_ms,rays_ms,draw_ms,total_ms,first_frame_ms,ao_samples,rays,ao_rays";
}

std::string CsvRow(const Row& r)
{
  std::ostringstream s;
  s.precision(6);
  s << r.Surface << "," << r.Renderer << "," << r.Frequency << "," << r.Weighting << ","
    << r.Precision << "," << r.Readback << "," << r.Triangles << "," << r.Effects << ","
    << r.Reference << "," << r.RMSE << "," << r.Max << "," << r.InteriorRMSE << "," << r.InteriorMax
    << "," << r.SilhouetteRMSE << "," << r.SilhouetteMax << "," << r.InteriorPixels << ","
    << r.SilhouettePixels << "," << r.NormalsMs << "," << r.BVHMs << "," << r.RaysMs << ","
    << r.DrawMs << "," << r.TotalMs() << "," << r.FirstFrameMs << "," << r.AOSamples << ","
    << r.Rays << "," << r.AORays;
  return s.str();
}

std::string MdRow(const Row& r)
{
  char b[512];
  std::snprintf(b, sizeof(b),
    "| %s | %s | %s | %s | %s | %s | %lld | %s | %d | %lld | %.4f | %.3f | %.4f | %.3f | %.4f | "
    "%.3f | %.3f | "
    "%.3f "
    "| %.3f | %.3f | %.3f |\n",
    r.Surface.c_str(), r.Renderer.c_str(), r.Frequency.c_str(), r.Weighting.c_str(),
    r.Precision.c_str(), r.Readback.c_str(), r.Triangles, r.Effects.c_str(), r.AOSamples, r.Rays,
    r.RMSE, r.Max, r.InteriorRMSE, r.InteriorMax, r.SilhouetteRMSE, r.SilhouetteMax, r.NormalsMs,
    r.BVHMs, r.RaysMs, r.DrawMs, r.TotalMs());
  return b;
}

/// The "Method" section of report.md.
std::string MethodSection(const ReportInfo& info)
{
  std::ostringstream md;
  md << "## Method\n\n"
     << "- Truth (sphere, torus, ellipsoid, falloff scene): "
        "`Examples/Study/vtkShadingStudyTruth.h`, "
        "one exact ray per pixel centre of the same VTK perspective camera, the exact surface "
        "point and normal (torus: bracketed sign change of its distance function, then "
        "bisection) and an independent double-precision Blinn-Phong evaluation (no "
        "vtkBlinnPhongCore.h, no Embree); the falloff scene's shadows are exact segment tests "
        "against the analytic sphere.\n"
     << "- Error: `Examples/Study/vtkShadingStudyMetrics.h`. RMSE and max absolute error over the "
        "RGB channels in [0, 1] radiance; *silhouette* pixels are those whose coverage differs "
        "from the truth's or that lie within 1 px of the truth's silhouette; *interior* pixels are "
        "covered in both; the overall figures cover both sets. GPU coverage: any non-black pixel "
        "(black background; the ambient term keeps every surface pixel at least "
        "ka Ia = 0.06 > 1/255).\n"
     << "- Read-back (`readback`): the GPU pass renders into an RGBA32F framebuffer "
        "(vtkFramebufferPass, vtkTextureObject::Float32, around the pass) whose colour texture is "
        "read with glGetTexImage(GL_RGBA, GL_FLOAT) and clamped to [0, 1] like the truth: "
        "`float32`, rounding floor 2^-24/sqrt 12 = "
     << Fmt("%.1e", ReadbackFloor("float32"))
     << ". `uint8` (only where the float texture could not be read) is the window's 8-bit "
        "pixels, floor 1/(255 sqrt 12) = "
     << Fmt("%.5f", QuantisationFloor())
     << ". The CPU reference's rows are `float64`: no read-back, its image is computed in "
        "double.\n"
     << "- Convergence: the slope of log(interior RMSE) against log(triangles), a least-squares "
        "fit over every level of one (surface, frequency, weighting) series of the GPU pass "
        "(second order in the edge length h is slope -1, since triangles ~ 1/h^2).\n"
     << "- Bunny: no analytic truth; the reference is the GPU Fragment image (area weighting) of "
        "the bunny after "
     << info.BunnySubdivisions + 1
     << " Loop subdivisions (vtkLoopSubdivisionFilter), so its error mixes shading and the "
        "geometric difference between a decimated/subdivided mesh and that limit surface. Coarser "
        "levels come from vtkQuadricDecimation.\n"
     << "- Falloff scene (unit sphere on a 6x6 plane, point light at (1.8, -1, 2.6), 1/r^2): the "
        "GPU pass (float; shadows via vtkRenderer::UseShadows, AO via "
        "SetAmbientOcclusionSamples, Embree visibility at the shading frequency) and the CPU "
        "reference renderer (Embree, double; `renderer` = cpu-reference) each render it without "
        "effects, with shadows and with shadows and AO. Rows without effects and with shadows are "
        "compared with the analytic truth (with exact shadows); AO has no analytic truth here, so "
        "shadows+ao rows ("
     << info.AOSamples
     << " AO rays per shading point, length 1) are compared with the CPU Fragment shadows+ao "
        "image of the finest level (its own row is therefore 0 by construction).\n"
     << "- AO sweep (`effects` = ao, `ao_samples` = 1 to 64): the GPU pass with AO alone (no "
        "shadows; default AO length, a tenth of the scene's diagonal) on the falloff level of "
     << info.AOSweepTriangles
     << " triangles at each frequency, against the same pass at the same "
        "frequency with "
     << info.AOReferenceSamples
     << " AO samples (read back in float like every GPU row). `rays` = "
        "GetNumberOfRaysLastFrame() (primary + shadow + AO) of the last frame. The verdict's AO "
        "line names, per frequency, the smallest sample count whose RMSE is within "
     << Fmt("%.0f", kAOFactor)
     << "x of the RMSE at the sweep's largest count, with its frame time (rays + draw).\n"
     << "- Time: normals_ms = vtkVertexNormals (fresh filter, median of 3; 0 for Face, which uses "
        "face normals); bvh_ms = Embree scene build (ReferenceRenderer::SetScene; for the GPU "
        "pass its GetLastBVHBuildTime() when the geometry was built); rays_ms = "
        "ReferenceRenderer::Render (all primary, shadow and AO rays and shading) or the GPU "
        "pass's CPU ray stage (GetLastRayTime(), median); draw_ms = "
        "median of "
     << info.Frames
     << " frames of vtkRenderWindow::Render() followed by a read-back of the pixels (which waits "
        "for the GPU), after one untimed warm-up frame (first_frame_ms in the CSV: upload and "
        "shader build); total_ms = the sum.\n"
     << "- Precision: the GPU pass computes in float; `cpu-reference`/`double` rows render the "
        "same sphere in double on the CPU; `double-points` rows compute the vertex normals from "
        "double-precision points (the mesh generator's points are float).\n\n";
  return md.str();
}
}

void WriteFigure8(
  const std::vector<Row>& rows, const std::vector<int>& levels, const std::string& path)
{
  const SceneSpec spec = AnalyticSpec("sphere");
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  const int cols = 3, nrows = static_cast<int>(levels.size());
  win->SetSize(cols * kImageSize, nrows * kImageSize);
  const int freqs[3] = { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX,
    vtkBlinnPhongPass::FRAGMENT };
  const char* titles[3] = { "Face (flat)", "Vertex (Gouraud)", "Fragment (Phong)" };
  for (int r = 0; r < nrows; ++r)
  {
    vtkSmartPointer<vtkPolyData> mesh = SurfaceMesh("sphere", levels[r]);
    vtkSmartPointer<vtkPolyData> pd = WithNormals(mesh, vtkVertexNormals::AREA, nullptr, 1);
    for (int c = 0; c < cols; ++c)
    {
      vtkNew<vtkRenderer> ren;
      const int row = nrows - 1 - r;
      ren->SetViewport(
        double(c) / cols, double(row) / nrows, double(c + 1) / cols, double(row + 1) / nrows);
      ren->SetBackground(0.0, 0.0, 0.0);
      ren->AutomaticLightCreationOff();
      vtkNew<vtkBlinnPhongPass> pass;
      pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
      pass->SetFrequency(freqs[c]);
      ren->SetPass(pass);
      ConfigureRenderer(ren, spec);
      ren->AddActor(MakeActor(pd, spec.Materials[0]));
      ren->ResetCameraClippingRange();
      const std::string f = FrequencyName(freqs[c]);
      const Row* m = Find(rows, "sphere", f, WeightingFor(f), mesh->GetNumberOfPolys());
      std::string label =
        std::string(titles[c]) + ", " + std::to_string(mesh->GetNumberOfPolys()) + " triangles";
      if (m)
      {
        label += "\nRMSE " + Fmt("%.4f", m->RMSE) + " (interior " + Fmt("%.4f", m->InteriorRMSE) +
          ")\nmax " + Fmt("%.3f", m->Max) + ", " + Fmt("%.2f", m->TotalMs()) + " ms";
      }
      vtkNew<vtkTextActor> text;
      text->SetInput(label.c_str());
      text->GetTextProperty()->SetFontSize(12);
      text->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
      text->SetPosition(4, 4);
      ren->AddActor2D(text);
      win->AddRenderer(ren);
    }
  }
  win->Render();
  WritePNG(win, path);
}

void WritePlot(const std::vector<Row>& rows, const std::string& path)
{
  ErrorPlot e;
  e.Title = "Sphere: error against time (GPU pass, llvmpipe, 256x256)";
  e.XTitle = "total time per configuration (normals + BVH + rays + draw), ms, log";
  e.YTitle = "RMSE against the analytic truth ([0,1] radiance), log";
  SetCurves(
    e, [&](const std::string& f) { return Curve(rows, "sphere", f, WeightingFor(f)); },
    [](const std::string& f, const std::vector<const Row*>&)
    { return f + " (" + WeightingFor(f) + ")"; });
  std::vector<const Row*> all;
  for (const Row& r : rows)
  {
    if (r.Surface == "sphere" && r.Effects == "none" && r.Renderer == "gpu-pass" &&
      r.Precision == "float")
    {
      all.push_back(&r);
    }
  }
  e.Extra = Pareto(all);
  e.ExtraName = "Pareto front (every GPU sphere configuration)";
  WriteErrorPlot(e, path);
}

void WriteAOPlot(const std::vector<Row>& rows, const std::string& path)
{
  ErrorPlot e;
  e.Title = "Falloff scene: AO error against frame time (GPU pass, llvmpipe, 256x256)";
  e.XTitle = "frame time (rays + draw), ms, log";
  e.YTitle = "RMSE against the same pass with the reference AO samples, log";
  e.Time = FrameTime;
  SetCurves(
    e, [&](const std::string& f) { return AOSweep(rows, f); },
    [](const std::string& f, const std::vector<const Row*>& c)
    {
      return c.empty() ? f
                       : f + ", AO samples " + std::to_string(c.front()->AOSamples) + " to " +
          std::to_string(c.back()->AOSamples);
    });
  WriteErrorPlot(e, path);
}

void WriteCsv(const std::vector<Row>& rows, const std::string& path)
{
  std::ofstream csv(path);
  csv << CsvHeader() << "\n";
  for (const Row& r : rows)
  {
    csv << CsvRow(r) << "\n";
  }
}

void WriteReport(const std::vector<Row>& rows, const ReportInfo& info, const std::string& path)
{
  std::ostringstream md;
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M", std::localtime(&now));
  md << "# vtkShading accuracy-cost study\n\n"
     << "- mode: " << ModeName(info.Mode) << ", " << rows.size() << " configurations, wall time "
     << Fmt("%.0f", info.WallS) << " s (" << date << ")\n"
     << "- OpenGL renderer: " << info.GLRenderer << "\n"
     << "- CPU: " << vtkShadingExamples::CPUModel() << " ("
     << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads, SMP " << vtkSMPTools::GetBackend()
     << ")\n"
     << "- images: " << kImageSize << "x" << kImageSize << ", one sample per pixel; truth images "
     << Fmt("%.0f", info.TruthMs) << " ms for the three analytic surfaces\n\n"
     << "## Verdict\n\n"
     << "Computed from the table below (GPU pass; Face uses face normals, Vertex and Fragment "
        "the area-weighted vertex normals unless stated):\n\n"
     << info.Verdict << "\n"
     << "## Convergence with tessellation\n\n"
     << info.Convergence << "\n"
     << MethodSection(info) << info.NormalsReport << "\n"
     << "# Shading: error against the truth and time\n\n"
     << "| surface | renderer | freq | weighting | precision | readback | triangles | effects | "
        "ao_samples | rays | RMSE | max | "
        "RMSE int | max int | RMSE sil | max sil | normals ms | BVH ms | rays ms | draw ms | "
        "total ms |\n"
     << "|---|---|---|---|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|-"
        "--:|---:|"
        "\n";
  for (const Row& r : rows)
  {
    md << MdRow(r);
  }
  md
    << "\nThe same figures, with pixel counts and first-frame times, are in `results.csv`. "
       "`figure8.png`: Face / Vertex / Fragment on the sphere at the three coarsest levels. "
       "`error_vs_time.png`: RMSE against total time on the sphere. `ao_error_vs_time.png`: the AO "
       "sweep's RMSE against frame time.\n";
  std::ofstream(path) << md.str();
}

} // namespace vtkShadingStudy
