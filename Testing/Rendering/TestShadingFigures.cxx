// SPDX-License-Identifier: BSD-3-Clause
/**
 * Regression images of the seed's figures, rendered with vtkBlinnPhongPass:
 *   Fig. 2  the three reflection components and their sum;
 *   Fig. 3  the specular lobe for several p;
 *   Fig. 8  flat / Gouraud / Phong on spheres at three tessellations;
 *   the bunny at the three frequencies;
 *   the falloff scene: the bunny on a ground plane, two point lights, shadows and AO, at the
 *   three frequencies.
 * Each image is checked twice against Testing/Data/Baseline/<name>.png: with VTK's
 * vtkTesting::RegressionTest (low threshold), and strictly (no shift, no averaging: every pixel
 * within 2/255 and the mean within 0.2/255). A missing baseline fails the test. Set
 * VTKSHADING_WRITE_BASELINES=1 to (re)write the baselines instead.
 */
#include "vtkBlinnPhongPass.h"
#include "vtkVertexNormals.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTesting.h"
#include "vtkTriangleFilter.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>

namespace
{
struct Cell
{
  vtkSmartPointer<vtkPolyData> Mesh;
  int Frequency = vtkBlinnPhongPass::FRAGMENT;
  double Ka = 0.1, Kd = 0.7, Ks = 0.5, P = 60.0;
  // The falloff scene of the seed: the mesh on a ground plane, two point lights, shadows and
  // ambient occlusion (0: off).
  bool Ground = false;
  int AOSamples = 0;
};

vtkSmartPointer<vtkPolyData> SphereMesh(int theta, int phi)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(1.0);
  s->SetThetaResolution(theta);
  s->SetPhiResolution(phi);
  vtkNew<vtkVertexNormals> n;
  n->SetInputConnection(s->GetOutputPort());
  n->SetWeightingToMax();
  n->Update();
  vtkSmartPointer<vtkPolyData> out = n->GetOutput();
  return out;
}

vtkSmartPointer<vtkPolyData> BunnyMesh()
{
  vtkNew<vtkPLYReader> r;
  r->SetFileName(VTKSHADING_DATA_DIR "/bunny.ply");
  vtkNew<vtkVertexNormals> n;
  n->SetInputConnection(r->GetOutputPort());
  n->Update();
  vtkSmartPointer<vtkPolyData> out = n->GetOutput();
  return out;
}

// Renders a grid of cells (one renderer and pass each), each framed on its mesh.
void RenderGrid(vtkRenderWindow* win, int cols, int rows, const std::vector<Cell>& cells)
{
  const int cw = 160, ch = 160;
  win->SetSize(cols * cw, rows * ch);
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  for (size_t k = 0; k < cells.size(); ++k)
  {
    const int c = static_cast<int>(k) % cols, r = rows - 1 - static_cast<int>(k) / cols;
    vtkNew<vtkRenderer> ren;
    ren->SetViewport(
      double(c) / cols, double(r) / rows, double(c + 1) / cols, double(r + 1) / rows);
    ren->SetBackground(0.08, 0.08, 0.1);
    ren->SetAmbient(1.0, 1.0, 1.0);
    ren->AutomaticLightCreationOff();
    vtkNew<vtkBlinnPhongPass> pass;
    pass->SetDelegatePass(vtkNew<vtkRenderStepsPass>());
    pass->SetFrequency(cells[k].Frequency);
    ren->SetPass(pass);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(cells[k].Mesh);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    p->SetAmbient(cells[k].Ka);
    p->SetDiffuse(cells[k].Kd);
    p->SetSpecular(cells[k].Ks);
    p->SetDiffuseColor(0.85, 0.55, 0.35);
    p->SetAmbientColor(0.85, 0.55, 0.35);
    vtkBlinnPhongPass::SetActorSpecularPower(actor, cells[k].P);
    ren->AddActor(actor);
    double b[6];
    cells[k].Mesh->GetBounds(b);
    const double cx = 0.5 * (b[0] + b[1]), cy = 0.5 * (b[2] + b[3]), cz = 0.5 * (b[4] + b[5]);
    const double size = std::max(b[1] - b[0], std::max(b[3] - b[2], b[5] - b[4]));
    vtkCamera* cam = ren->GetActiveCamera();
    cam->SetFocalPoint(cx, cy, cz);
    cam->SetPosition(cx, cy, cz + 2.4 * size);
    if (cells[k].Ground)
    {
      vtkNew<vtkPlaneSource> ground;
      ground->SetOrigin(cx - size, b[2], cz - size);
      ground->SetPoint1(cx + size, b[2], cz - size);
      ground->SetPoint2(cx - size, b[2], cz + size);
      ground->SetResolution(24, 24);
      vtkNew<vtkTriangleFilter> tri;
      tri->SetInputConnection(ground->GetOutputPort());
      vtkNew<vtkPolyDataMapper> gm;
      gm->SetInputConnection(tri->GetOutputPort());
      vtkNew<vtkActor> ga;
      ga->SetMapper(gm);
      ga->GetProperty()->SetAmbient(cells[k].Ka);
      ga->GetProperty()->SetDiffuse(0.45);
      ga->GetProperty()->SetSpecular(0.0);
      ren->AddActor(ga);
      ren->SetUseShadows(true);
      pass->SetAmbientOcclusionSamples(cells[k].AOSamples);
      cam->SetFocalPoint(cx, b[2] + 0.25 * size, cz);
      cam->SetPosition(cx + 0.6 * size, cy + 2.0 * size, cz + 2.6 * size);
      vtkNew<vtkLight> second;
      second->SetLightTypeToSceneLight();
      second->SetPositional(true);
      second->SetConeAngle(180.0);
      second->SetPosition(cx - 1.0 * size, cy + 0.6 * size, cz + 0.4 * size);
      second->SetColor(0.6, 0.7, 1.0);
      second->SetIntensity(0.6 * size * size);
      ren->AddLight(second);
    }
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(30.0);
    ren->ResetCameraClippingRange();
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(true);
    light->SetConeAngle(180.0);
    light->SetPosition(cx + 0.8 * size, cy + 1.0 * size, cz + 1.6 * size);
    light->SetFocalPoint(cx, cy, cz);
    light->SetIntensity(4.0 * size * size);
    ren->AddLight(light);
    win->AddRenderer(ren);
  }
  win->Render();
}

void CheckAgainstBaseline(vtkRenderWindow* win, const std::string& name)
{
  const std::string baseline = std::string(VTKSHADING_BASELINE_DIR) + "/" + name + ".png";
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  const char* write = std::getenv("VTKSHADING_WRITE_BASELINES");
  if (write && std::string(write) == "1")
  {
    vtkNew<vtkPNGWriter> w;
    w->SetFileName(baseline.c_str());
    w->SetInputConnection(grab->GetOutputPort());
    w->Write();
    std::printf("wrote %s\n", baseline.c_str());
    return;
  }
  ASSERT_TRUE(std::ifstream(baseline).good()) << "missing baseline " << baseline;
  // 1. VTK's own regression test, with a low threshold.
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(baseline.c_str());
  testing->AddArgument("-T");
  testing->AddArgument(VTKSHADING_TEST_OUTPUT_DIR);
  testing->SetRenderWindow(win);
  EXPECT_EQ(testing->RegressionTest(0.05), vtkTesting::PASSED) << name;
  // 2. Strict: no shift, no averaging.
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.c_str());
  reader->Update();
  vtkImageData* a = grab->GetOutput();
  vtkImageData* b = reader->GetOutput();
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  ASSERT_EQ(da[0], db[0]);
  ASSERT_EQ(da[1], db[1]);
  const int nb = b->GetNumberOfScalarComponents();
  int worst = 0;
  double sum = 0.0;
  for (int j = 0; j < da[1]; ++j)
  {
    for (int i = 0; i < da[0]; ++i)
    {
      const unsigned char* pa = static_cast<unsigned char*>(a->GetScalarPointer(i, j, 0));
      const unsigned char* pb = static_cast<unsigned char*>(b->GetScalarPointer(i, j, 0));
      for (int k = 0; k < 3 && k < nb; ++k)
      {
        const int d = std::abs(int(pa[k]) - int(pb[k]));
        worst = std::max(worst, d);
        sum += d;
      }
    }
  }
  EXPECT_LE(worst, 2) << name;
  EXPECT_LE(sum / (3.0 * da[0] * da[1]), 0.2) << name;
  if (worst > 2 || sum / (3.0 * da[0] * da[1]) > 0.2)
  {
    // The image that failed, beside the test's other outputs, to compare with the baseline.
    const std::string failed = std::string(VTKSHADING_TEST_OUTPUT_DIR) + "/" + name + ".png";
    vtkNew<vtkPNGWriter> w;
    w->SetFileName(failed.c_str());
    w->SetInputConnection(grab->GetOutputPort());
    w->Write();
    std::printf("wrote %s\n", failed.c_str());
  }
}
}

TEST(Figures, ReflectionComponentsFig2)
{
  const auto mesh = SphereMesh(64, 32);
  std::vector<Cell> cells(4);
  for (auto& c : cells)
  {
    c.Mesh = mesh;
  }
  cells[0].Kd = cells[0].Ks = 0.0; // ambient
  cells[1].Ka = cells[1].Ks = 0.0; // diffuse
  cells[2].Ka = cells[2].Kd = 0.0; // specular
  vtkNew<vtkRenderWindow> win;
  RenderGrid(win, 4, 1, cells);
  CheckAgainstBaseline(win, "fig2-components");
}

TEST(Figures, SpecularLobesFig3)
{
  const auto mesh = SphereMesh(64, 32);
  std::vector<Cell> cells;
  for (double p : { 5.0, 20.0, 100.0, 500.0 })
  {
    Cell c;
    c.Mesh = mesh;
    c.Ka = 0.0;
    c.Kd = 0.15;
    c.Ks = 0.8;
    c.P = p;
    cells.push_back(c);
  }
  vtkNew<vtkRenderWindow> win;
  RenderGrid(win, 4, 1, cells);
  CheckAgainstBaseline(win, "fig3-specular-lobes");
}

TEST(Figures, FrequenciesAndTessellationsFig8)
{
  std::vector<Cell> cells;
  for (int res : { 8, 16, 48 })
  {
    const auto mesh = SphereMesh(res, res / 2 + 1);
    for (int f :
      { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
    {
      Cell c;
      c.Mesh = mesh;
      c.Frequency = f;
      cells.push_back(c);
    }
  }
  vtkNew<vtkRenderWindow> win;
  RenderGrid(win, 3, 3, cells);
  CheckAgainstBaseline(win, "fig8-frequencies");
}

// The bunny at the three frequencies (on a ground plane with shadows and AO, or alone).
static std::vector<Cell> BunnyCells(bool ground)
{
  const auto mesh = BunnyMesh();
  std::vector<Cell> cells;
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
  {
    Cell c;
    c.Mesh = mesh;
    c.Frequency = f;
    if (ground)
    {
      c.Ka = 0.3;
      c.Ground = true;
      c.AOSamples = 16;
    }
    cells.push_back(c);
  }
  return cells;
}

TEST(Figures, BunnyAtEveryFrequency)
{
  vtkNew<vtkRenderWindow> win;
  RenderGrid(win, 3, 1, BunnyCells(false));
  CheckAgainstBaseline(win, "bunny-frequencies");
}

TEST(Figures, BunnyOnGroundShadowsAOAtEveryFrequency)
{
  vtkNew<vtkRenderWindow> win;
  RenderGrid(win, 3, 1, BunnyCells(true));
  CheckAgainstBaseline(win, "bunny-ground-shadows-ao");
}
