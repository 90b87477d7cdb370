// SPDX-License-Identifier: BSD-3-Clause
// GPU tests of vtkBlinnPhongPass: pixels against the CPU model (vtkBlinnPhongCore.h).
#include "vtkBlinnPhongPassTestScene.h"

#include "vtkShadingDisplay.h"
#include "vtkShadingTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkLineSource.h"
#include "vtkOutputWindow.h"
#include "vtkSphereSource.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>

using namespace vtkBlinnPhongTest;

namespace
{

// One X connection for the whole run (see Examples/Common/vtkShadingDisplay.h).
class KeepDisplayOpen : public ::testing::Environment
{
public:
  void SetUp() override { this->Display = vtkshade::OpenDisplay(); }
  void TearDown() override { vtkshade::CloseDisplay(this->Display); }
  void* Display = nullptr;
};
::testing::Environment* const kKeepDisplayOpen =
  ::testing::AddGlobalTestEnvironment(new KeepDisplayOpen);

constexpr int kSize = 200;
constexpr double kTolerance = 2.0; // per channel, in 1/255

// The coarse sphere of the frequency tests, with a highlight.
vtkSmartPointer<vtkActor> AddSphere(Scene& scene)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(8);
  sphere->SetRadius(1.0);
  sphere->Update();
  vtkSmartPointer<vtkActor> actor = MakeActor(sphere->GetOutput());
  actor->GetProperty()->SetColor(0.8, 0.5, 0.3);
  actor->GetProperty()->SetAmbient(0.1);
  actor->GetProperty()->SetDiffuse(0.7);
  actor->GetProperty()->SetSpecular(0.8);
  actor->GetProperty()->SetSpecularPower(30.0);
  scene.Renderer->AddActor(actor);
  scene.LookAt(glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0));
  scene.AddLight(glm::dvec3(1.0, 1.5, 3.0), false, 1.0);
  return actor;
}

// Compares the image with the model at a grid of pixel centres on the plane z = planeZ.
// Returns the number of samples checked; `skip` excludes samples (e.g. near a light).
template <typename Skip>
int CheckPlane(Scene& scene, const Image& img, vtkActor* actor, double planeZ, const glm::dvec3& n,
  Skip skip, int grid = 9)
{
  int checked = 0;
  for (int gj = 0; gj < grid; ++gj)
  {
    for (int gi = 0; gi < grid; ++gi)
    {
      const int i = (gi + 1) * img.W / (grid + 1);
      const int j = (gj + 1) * img.H / (grid + 1);
      const glm::dvec3 p = scene.Unproject(i, j, planeZ);
      if (skip(p))
      {
        continue;
      }
      const glm::dvec3 expected = scene.Model(actor, p, n) * 255.0;
      const unsigned char* px = img.At(i, j);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_NEAR(px[k], expected[k], kTolerance)
          << "pixel (" << i << "," << j << ") channel " << k << " world (" << p.x << "," << p.y
          << "," << p.z << ")";
      }
      ++checked;
    }
  }
  return checked;
}

int CheckPlane(Scene& scene, const Image& img, vtkActor* actor, double planeZ,
  const glm::dvec3& n = glm::dvec3(0.0, 0.0, 1.0))
{
  return CheckPlane(scene, img, actor, planeZ, n, [](const glm::dvec3&) { return false; });
}

// The plane scene of the model tests: square [-2,2]^2 at z = 0, camera at (0,0,6).
vtkSmartPointer<vtkActor> AddPlane(
  Scene& scene, const glm::dvec3& offset = glm::dvec3(0.0), double normalZ = 1.0)
{
  vtkSmartPointer<vtkActor> actor = MakeActor(MakeSquare(offset, 2.0, normalZ));
  vtkProperty* pr = actor->GetProperty();
  pr->SetAmbientColor(1.0, 0.5, 0.2);
  pr->SetDiffuseColor(0.8, 0.6, 0.4);
  pr->SetSpecularColor(1.0, 1.0, 1.0);
  pr->SetAmbient(0.1);
  pr->SetDiffuse(0.7);
  pr->SetSpecular(0.5);
  pr->SetSpecularPower(20.0);
  scene.Renderer->AddActor(actor);
  scene.Renderer->SetAmbient(0.0, 0.0, 0.0);
  scene.LookAt(offset + glm::dvec3(0.0, 0.0, 6.0), offset);
  return actor;
}

// Width (pixels) of the highlight along the row through the image centre: red > half the peak.
int HighlightWidth(const Image& img)
{
  const int j = img.H / 2;
  int peak = 0;
  for (int i = 0; i < img.W; ++i)
  {
    peak = std::max(peak, int(img.At(i, j)[0]));
  }
  int width = 0;
  for (int i = 0; i < img.W; ++i)
  {
    width += 2 * int(img.At(i, j)[0]) > peak ? 1 : 0;
  }
  return width;
}

} // namespace

//------------------------------------------------------------------------------
// 1. Face: every triangle's interior has one colour.
TEST(FaceMode, OneColourPerTriangle)
{
  Scene scene(kSize, kSize);
  vtkSmartPointer<vtkActor> actor = AddSphere(scene);
  scene.Pass->SetFrequencyToFace();
  const Image shaded = scene.Render();

  // The id image: each cell a unique flat colour, lighting off, no pass.
  vtkPolyData* pd = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
  vtkNew<vtkPolyData> ids;
  ids->ShallowCopy(pd);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  const vtkIdType nc = ids->GetNumberOfCells();
  ASSERT_LT(nc, 255);
  for (vtkIdType c = 0; c < nc; ++c)
  {
    colors->InsertNextTuple3(static_cast<double>(c + 1), 255.0 - 2.0 * c, 128.0);
  }
  ids->GetCellData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> idMapper;
  idMapper->SetInputData(ids);
  idMapper->SetScalarModeToUseCellData();
  idMapper->SetColorModeToDirectScalars();
  actor->SetMapper(idMapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetAmbient(1.0); // unlit colour = ambient + diffuse: exactly the id
  actor->GetProperty()->SetDiffuse(0.0);
  scene.UsePass(false);
  const Image idImg = scene.Render();

  if (getenv("BP_DUMP"))
  {
    for (int w = 0; w < 2; ++w)
    {
      const Image& im = w ? idImg : shaded;
      FILE* f = fopen(w ? "/tmp/bp_id.ppm" : "/tmp/bp_face.ppm", "wb");
      fprintf(f, "P6 %d %d 255\n", im.W, im.H);
      for (int j = im.H - 1; j >= 0; --j)
        for (int i = 0; i < im.W; ++i)
          fwrite(im.At(i, j), 1, 3, f);
      fclose(f);
    }
  }
  std::map<int, std::pair<glm::ivec3, glm::ivec3>> range; // id -> (min, max)
  const int r = 2;                                        // exclude pixels near id boundaries
  for (int j = r; j < kSize - r; ++j)
  {
    for (int i = r; i < kSize - r; ++i)
    {
      const int id = idImg.At(i, j)[0];
      if (id == 0)
      {
        continue;
      }
      bool interior = true;
      for (int dj = -r; dj <= r && interior; ++dj)
      {
        for (int di = -r; di <= r && interior; ++di)
        {
          interior = std::equal(idImg.At(i, j), idImg.At(i, j) + 3, idImg.At(i + di, j + dj));
        }
      }
      if (!interior)
      {
        continue;
      }
      const glm::ivec3 c(shaded.At(i, j)[0], shaded.At(i, j)[1], shaded.At(i, j)[2]);
      auto it = range.find(id);
      if (it == range.end())
      {
        range[id] = { c, c };
      }
      else
      {
        it->second.first = glm::min(it->second.first, c);
        it->second.second = glm::max(it->second.second, c);
      }
    }
  }
  EXPECT_GE(range.size(), 20u);
  std::set<int> distinctReds;
  int brightest = 0;
  for (const auto& e : range)
  {
    const glm::ivec3 spread = e.second.second - e.second.first;
    EXPECT_LE(std::max({ spread.x, spread.y, spread.z }), 1)
      << "triangle id " << e.first << " min " << e.second.first.x << "," << e.second.first.y << ","
      << e.second.first.z << " max " << e.second.second.x << "," << e.second.second.y << ","
      << e.second.second.z;
    distinctReds.insert(e.second.first.x);
    brightest = std::max(brightest, e.second.second.y);
  }
  EXPECT_GE(distinctReds.size(), 10u); // it is shaded, not one flat colour
  EXPECT_GT(brightest, 150);           // and a facet carries the highlight
}

//------------------------------------------------------------------------------
// 2. Vertex and Fragment differ, and both differ from Face.
TEST(Frequencies, ImagesDiffer)
{
  Scene scene(kSize, kSize);
  AddSphere(scene);
  scene.Pass->SetFrequencyToFace();
  const Image face = scene.Render();
  scene.Pass->SetFrequencyToVertex();
  const Image vertex = scene.Render();
  scene.Pass->SetFrequencyToFragment();
  const Image fragment = scene.Render();
  EXPECT_STREQ(scene.Pass->GetFrequencyAsString(), "Fragment");
  const double vf = MeanAbsDiff(vertex, fragment);
  const double fv = MeanAbsDiff(face, vertex);
  const double ff = MeanAbsDiff(face, fragment);
  std::cout << "mean abs diff vertex/fragment " << vf * 255 << ", face/vertex " << fv * 255
            << ", face/fragment " << ff * 255 << " (1/255)\n";
  EXPECT_GT(vf, 3.0 / 255.0);
  EXPECT_GT(fv, 3.0 / 255.0);
  EXPECT_GT(ff, 3.0 / 255.0);
}

// Vertex frequency on the square: the colour is the (perspective-correct) interpolation of the
// model at the three corners; Face: the model at the centroid with the face normal.
TEST(Frequencies, VertexAndFaceMatchModel)
{
  Scene scene(kSize, kSize);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene);
  scene.AddLight(glm::dvec3(0.3, -0.2, 1.5), true, 2.0);
  const glm::dvec3 n(0.0, 0.0, 1.0);
  vtkPolyData* pd = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());

  scene.Pass->SetFrequencyToVertex();
  Image img = scene.Render();
  int checked = 0;
  for (int s = 0; s < 2; ++s)
  {
    for (int t = 0; t < 2; ++t)
    {
      const int i = kSize / 4 + s * kSize / 2, j = kSize / 4 + t * kSize / 2 + 7;
      const glm::dvec3 p = scene.Unproject(i, j, 0.0);
      for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
      {
        vtkIdType npts;
        const vtkIdType* pts;
        pd->GetCellPoints(c, npts, pts);
        glm::dvec3 v[3];
        for (int k = 0; k < 3; ++k)
        {
          v[k] = glm::make_vec3(pd->GetPoint(pts[k]));
        }
        // barycentric coordinates of p (z = 0 plane)
        const double area = glm::cross(v[1] - v[0], v[2] - v[0]).z;
        const double w0 = glm::cross(v[1] - p, v[2] - p).z / area;
        const double w1 = glm::cross(v[2] - p, v[0] - p).z / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0.02 || w1 < 0.02 || w2 < 0.02)
        {
          continue;
        }
        // unclamped model at the vertices, interpolated, then clamped
        glm::dvec3 sum(0.0);
        const glm::dvec3 L0 = scene.Model(actor, v[0], n), L1 = scene.Model(actor, v[1], n),
                         L2 = scene.Model(actor, v[2], n);
        ASSERT_TRUE(glm::all(glm::lessThan(L0, glm::dvec3(1.0))));
        ASSERT_TRUE(glm::all(glm::lessThan(L1, glm::dvec3(1.0))));
        ASSERT_TRUE(glm::all(glm::lessThan(L2, glm::dvec3(1.0))));
        sum = w0 * L0 + w1 * L1 + w2 * L2;
        for (int k = 0; k < 3; ++k)
        {
          EXPECT_NEAR(img.At(i, j)[k], 255.0 * sum[k], kTolerance)
            << "vertex pixel " << i << "," << j;
        }
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 3);

  scene.Pass->SetFrequencyToFace();
  img = scene.Render();
  checked = 0;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    pd->GetCellPoints(c, npts, pts);
    glm::dvec3 centroid(0.0);
    for (int k = 0; k < 3; ++k)
    {
      centroid += glm::make_vec3(pd->GetPoint(pts[k])) / 3.0;
    }
    const glm::dvec3 expected = scene.Model(actor, centroid, n) * 255.0;
    // sample the pixel under the centroid
    for (int j = 0; j < kSize; j += 5)
    {
      for (int i = 0; i < kSize; i += 5)
      {
        const glm::dvec3 p = scene.Unproject(i, j, 0.0);
        if (glm::length(p - centroid) < 0.15)
        {
          for (int k = 0; k < 3; ++k)
          {
            EXPECT_NEAR(img.At(i, j)[k], expected[k], kTolerance) << "face pixel " << i << "," << j;
          }
          ++checked;
        }
      }
    }
  }
  EXPECT_GE(checked, 2);
}

//------------------------------------------------------------------------------
// 3. Fragment frequency equals the model at the world point under each pixel.
TEST(Model, PositionalLight)
{
  Scene scene(kSize, kSize);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene);
  scene.AddLight(
    glm::dvec3(0.3, -0.2, 1.5), true, 2.0, glm::dvec3(1.0, 0.9, 0.8), glm::dvec3(0.9, 1.0, 1.0));
  const Image img = scene.Render();
  EXPECT_EQ(CheckPlane(scene, img, actor, 0.0), 81);
}

TEST(Model, RendererAmbientIsUsed)
{
  Scene scene(kSize, kSize);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene);
  actor->GetProperty()->SetAmbient(0.4);
  scene.AddLight(glm::dvec3(0.3, -0.2, 1.5), true, 2.0);
  const Image dark = scene.Render();
  scene.Renderer->SetAmbient(0.3, 0.4, 0.5);
  const Image lit = scene.Render();
  EXPECT_EQ(CheckPlane(scene, lit, actor, 0.0), 81);
  // ka Ia = 0.4 (1, 0.5, 0.2) (0.3, 0.4, 0.5) = (0.12, 0.08, 0.04) more, where not saturated
  const unsigned char* a = dark.At(20, 20);
  const unsigned char* b = lit.At(20, 20);
  EXPECT_NEAR(b[0] - a[0], 0.12 * 255, 1.5);
  EXPECT_NEAR(b[1] - a[1], 0.08 * 255, 1.5);
  EXPECT_NEAR(b[2] - a[2], 0.04 * 255, 1.5);
}

TEST(Model, NoSpecular)
{
  Scene scene(kSize, kSize);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene);
  actor->GetProperty()->SetSpecular(0.0);
  scene.Renderer->SetAmbient(0.2, 0.2, 0.2);
  scene.AddLight(glm::dvec3(0.3, -0.2, 1.5), true, 2.0);
  const Image img = scene.Render();
  EXPECT_EQ(CheckPlane(scene, img, actor, 0.0), 81);
}

TEST(Model, VTKAttenuationSpotAndDirectional)
{
  Scene scene(kSize, kSize);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene);
  scene.Pass->SetFalloffToVTKAttenuation();
  vtkLight* spot = scene.AddLight(glm::dvec3(-0.5, 0.4, 2.0), true, 1.5, glm::dvec3(0.2, 0.9, 0.3),
    glm::dvec3(1.0), glm::dvec3(0.2, -0.3, 0.0));
  spot->SetConeAngle(30.0);
  spot->SetExponent(2.0);
  spot->SetAttenuationValues(1.0, 0.2, 0.1);
  scene.AddLight(glm::dvec3(1.0, 1.0, 3.0), false, 0.3, glm::dvec3(0.5, 0.5, 1.0));
  const Image img = scene.Render();
  EXPECT_EQ(CheckPlane(scene, img, actor, 0.0), 81);
}

TEST(Model, HighlightNarrowsAsPowerGrows)
{
  Scene scene(kSize, kSize);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene);
  vtkProperty* pr = actor->GetProperty();
  pr->SetAmbient(0.0);
  pr->SetDiffuse(0.0);
  pr->SetSpecular(1.0);
  scene.AddLight(glm::dvec3(0.0, 0.0, 1.2), true, 1.2);
  int last = std::numeric_limits<int>::max();
  for (double p : { 10.0, 50.0, 200.0 })
  {
    ASSERT_TRUE(vtkBlinnPhongPass::SetActorSpecularPower(actor, p)); // 200 > vtkProperty's 128
    const Image img = scene.Render();
    const int width = HighlightWidth(img);
    std::cout << "p = " << p << ": highlight width " << width << " px\n";
    EXPECT_LT(width, last);
    EXPECT_GT(width, 0);
    last = width;
    EXPECT_EQ(CheckPlane(scene, img, actor, 0.0), 81);
  }
}

//------------------------------------------------------------------------------
// 4. Hard cases: the pixels are the model's defined values, without and with shadows (nothing
// occludes these scenes, so shadow rays must change nothing: no acne, no NaN).
class HardCases : public ::testing::TestWithParam<bool>
{
protected:
  void Shadows(Scene& scene) { scene.Renderer->SetUseShadows(this->GetParam()); }
};

TEST_P(HardCases, LightOnTheSurface)
{
  Scene scene(kSize, kSize);
  this->Shadows(scene);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene);
  scene.Renderer->SetAmbient(0.5, 0.5, 0.5);
  const glm::dvec3 lp(0.33, 0.21, 0.0);
  scene.AddLight(lp, true, 2.0);
  const Image img = scene.Render();
  // n.l = 0 everywhere but at the light: ambient only (float noise is allowed very near it)
  const int checked = CheckPlane(scene, img, actor, 0.0, glm::dvec3(0.0, 0.0, 1.0),
    [&](const glm::dvec3& p) { return glm::length(p - lp) < 0.1; });
  EXPECT_GE(checked, 75);
}

TEST_P(HardCases, LightOppositeToView)
{
  // Parallel projection, normals (0,0,-1) on front-facing triangles and a directional light
  // along -z: l = -v exactly, n.l = 1, l + v = 0: diffuse only, no specular (no NaN).
  Scene scene(kSize, kSize);
  this->Shadows(scene);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene, glm::dvec3(0.0), -1.0);
  scene.LookAt(glm::dvec3(0.0, 0.0, 6.0), glm::dvec3(0.0), true, 1.6);
  scene.AddLight(glm::dvec3(0.0, 0.0, -1.0), false, 1.0);
  actor->GetProperty()->SetSpecular(1.0);
  const Image img = scene.Render();
  EXPECT_EQ(CheckPlane(scene, img, actor, 0.0, glm::dvec3(0.0, 0.0, -1.0)), 81);
  const glm::dvec3 expected = 0.7 * glm::dvec3(0.8, 0.6, 0.4) * 255.0;
  EXPECT_NEAR(img.At(kSize / 2, kSize / 2)[0], expected.x, kTolerance);
  EXPECT_NEAR(img.At(kSize / 2, kSize / 2)[2], expected.z, kTolerance);
}

TEST_P(HardCases, PowerZero)
{
  Scene scene(kSize, kSize);
  this->Shadows(scene);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene);
  actor->GetProperty()->SetSpecularPower(0.0);
  actor->GetProperty()->SetSpecular(0.2);
  scene.AddLight(glm::dvec3(0.3, -0.2, 1.5), true, 1.0);
  const Image img = scene.Render();
  EXPECT_EQ(CheckPlane(scene, img, actor, 0.0), 81);
}

TEST_P(HardCases, PowerHuge)
{
  Scene scene(kSize, kSize);
  this->Shadows(scene);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene);
  ASSERT_TRUE(vtkBlinnPhongPass::SetActorSpecularPower(actor, 1e4));
  scene.AddLight(glm::dvec3(0.3, -0.2, 1.5), true, 2.0);
  const Image img = scene.Render();
  EXPECT_EQ(CheckPlane(scene, img, actor, 0.0), 81);
}

TEST_P(HardCases, LightBehindTheSurface)
{
  Scene scene(kSize, kSize);
  this->Shadows(scene);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene);
  scene.Renderer->SetAmbient(0.5, 0.5, 0.5);
  actor->GetProperty()->SetSpecular(1.0);
  scene.AddLight(glm::dvec3(0.1, 0.1, -0.5), true, 5.0);
  const Image img = scene.Render();
  EXPECT_EQ(CheckPlane(scene, img, actor, 0.0), 81);
  // no highlight anywhere: every pixel of the square is the ambient term
  const glm::dvec3 ambient = 0.1 * glm::dvec3(1.0, 0.5, 0.2) * 0.5 * 255.0;
  int maxRed = 0;
  for (int j = 0; j < kSize; ++j)
  {
    for (int i = 0; i < kSize; ++i)
    {
      maxRed = std::max(maxRed, int(img.At(i, j)[0]));
    }
  }
  EXPECT_LE(maxRed, ambient.x + kTolerance);
}

TEST_P(HardCases, FarLight)
{
  Scene scene(kSize, kSize);
  this->Shadows(scene);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene);
  scene.AddLight(glm::dvec3(3e5, 2e5, 1e6), true, 1.2e12);
  const Image img = scene.Render();
  EXPECT_EQ(CheckPlane(scene, img, actor, 0.0), 81);
  EXPECT_GT(img.At(kSize / 2, kSize / 2)[0], 60); // lit: I / r^2 ~ 1
}

TEST_P(HardCases, LargeCoordinateOffset)
{
  Scene scene(kSize, kSize);
  this->Shadows(scene);
  const glm::dvec3 offset(1e5, -1e5, 1e5);
  vtkSmartPointer<vtkActor> actor = AddPlane(scene, offset);
  scene.AddLight(offset + glm::dvec3(0.3, -0.2, 1.5), true, 2.0);
  const Image img = scene.Render();
  EXPECT_EQ(CheckPlane(scene, img, actor, offset.z), 81);
}

TEST_P(HardCases, AllFrequenciesFiniteAndBounded)
{
  // The hard lights at every frequency: the square renders (no NaN turned black) everywhere.
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX })
  {
    Scene scene(kSize, kSize);
    this->Shadows(scene);
    this->Shadows(scene);
    vtkSmartPointer<vtkActor> actor = AddPlane(scene);
    scene.Renderer->SetAmbient(0.5, 0.5, 0.5);
    ASSERT_TRUE(vtkBlinnPhongPass::SetActorSpecularPower(actor, 1e4));
    scene.AddLight(glm::dvec3(0.33, 0.21, 0.0), true, 2.0);
    scene.AddLight(glm::dvec3(0.0, 0.0, -1.0), false, 1.0);
    scene.AddLight(glm::dvec3(3e5, 2e5, 1e6), true, 1.2e12);
    scene.Pass->SetFrequency(f);
    const Image img = scene.Render();
    for (int j = kSize / 10; j < kSize - kSize / 10; j += 3)
    {
      for (int i = kSize / 10; i < kSize - kSize / 10; i += 3)
      {
        ASSERT_FALSE(img.IsBackground(i, j)) << "frequency " << f << " pixel " << i << "," << j;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ShadowsOffOn, HardCases, ::testing::Bool());

//------------------------------------------------------------------------------
// 5. Switching frequency re-uses the shaders.
TEST(ShaderCache, SwitchingBackDoesNotRebuild)
{
  Scene scene(kSize, kSize);
  vtkSmartPointer<vtkActor> actor = AddSphere(scene);
  std::set<void*> programs;
  vtkNew<vtkCallbackCommand> onShader;
  onShader->SetClientData(&programs);
  onShader->SetCallback([](vtkObject*, unsigned long, void* client, void* call)
    { static_cast<std::set<void*>*>(client)->insert(call); });
  actor->GetMapper()->AddObserver(vtkCommand::UpdateShaderEvent, onShader);

  std::vector<Image> first;
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
  {
    scene.Pass->SetFrequency(f);
    first.push_back(scene.Render());
  }
  const vtkIdType builds = scene.Pass->GetNumberOfShaderBuilds();
  const size_t nprograms = programs.size();
  EXPECT_GE(builds, 3);
  EXPECT_EQ(nprograms, 3u);
  scene.Pass->SetFrequencyToFace();
  const Image again = scene.Render();
  EXPECT_EQ(again.RGBA, first[0].RGBA);
  int k = 0;
  for (int f : { vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT, vtkBlinnPhongPass::FACE })
  {
    scene.Pass->SetFrequency(f);
    const Image img = scene.Render();
    EXPECT_EQ(img.RGBA, first[(k + 1) % 3].RGBA) << "frequency " << f;
    ++k;
  }
  EXPECT_EQ(scene.Pass->GetNumberOfShaderBuilds(), builds);
  EXPECT_EQ(programs.size(), nprograms); // the compiled programs are reused
}

//------------------------------------------------------------------------------
// 6. Unlit props render as without the pass.
TEST(Unlit, LinesTextAndUnlitSurfaces)
{
  Scene scene(kSize, kSize);
  vtkNew<vtkLineSource> line;
  line->SetPoint1(-1.0, -0.8, 0.0);
  line->SetPoint2(1.0, 0.7, 0.0);
  vtkNew<vtkPolyDataMapper> lineMapper;
  lineMapper->SetInputConnection(line->GetOutputPort());
  vtkNew<vtkActor> lineActor;
  lineActor->SetMapper(lineMapper);
  lineActor->GetProperty()->SetColor(1.0, 0.2, 0.1);
  scene.Renderer->AddActor(lineActor);

  vtkSmartPointer<vtkActor> flat = MakeActor(MakeSquare(glm::dvec3(0.8, 0.8, -0.5), 0.4));
  flat->GetProperty()->LightingOff();
  flat->GetProperty()->SetColor(0.2, 0.4, 0.9);
  scene.Renderer->AddActor(flat);

  vtkNew<vtkTextActor> text;
  text->SetInput("Blinn-Phong");
  text->GetTextProperty()->SetFontSize(24);
  text->GetTextProperty()->SetColor(1.0, 1.0, 0.0);
  text->SetDisplayPosition(10, 10);
  scene.Renderer->AddActor2D(text);

  scene.LookAt(glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0));
  scene.AddLight(glm::dvec3(1.0, 1.0, 3.0), true, 10.0);

  scene.UsePass(false);
  const Image without = scene.Render();
  scene.UsePass(true);
  const Image with = scene.Render();
  EXPECT_EQ(scene.Pass->GetNumberOfShaderBuilds(), 0); // nothing lit: nothing rewritten
  int foreground = 0, different = 0;
  for (int j = 0; j < kSize; ++j)
  {
    for (int i = 0; i < kSize; ++i)
    {
      foreground += with.IsBackground(i, j) ? 0 : 1;
      different += std::equal(with.At(i, j), with.At(i, j) + 3, without.At(i, j)) ? 0 : 1;
    }
  }
  EXPECT_GT(foreground, 300);
  EXPECT_EQ(different, 0);
}

//------------------------------------------------------------------------------
TEST(Settings, InvalidValuesAreRejected)
{
  vtkNew<vtkBlinnPhongPass> pass;
  vtkNew<vtkShadingTest::MessageCatcher> catcher;
  catcher->Watch(pass);
  EXPECT_EQ(pass->GetFrequency(), vtkBlinnPhongPass::FRAGMENT);
  pass->SetFrequency(7);
  pass->SetFrequency(-1);
  EXPECT_EQ(pass->GetFrequency(), vtkBlinnPhongPass::FRAGMENT);
  pass->SetFalloff(3);
  EXPECT_EQ(pass->GetFalloff(), vtkBlinnPhongPass::INVERSE_SQUARE);
  pass->SetMinimumDistance(-1.0);
  pass->SetMinimumDistance(0.0);
  pass->SetMinimumDistance(std::numeric_limits<double>::quiet_NaN());
  pass->SetMinimumDistance(std::numeric_limits<double>::infinity());
  EXPECT_EQ(pass->GetMinimumDistance(), 1e-6);
  EXPECT_EQ(catcher->Errors.size(), 7u);
  pass->SetMinimumDistance(1e-3);
  EXPECT_EQ(pass->GetMinimumDistance(), 1e-3);
  pass->SetFrequencyToVertex();
  EXPECT_STREQ(pass->GetFrequencyAsString(), "Vertex");

  vtkNew<vtkActor> actor;
  vtkNew<vtkShadingTest::MessageCatcher> actorCatcher;
  actorCatcher->Watch(actor);
  EXPECT_FALSE(vtkBlinnPhongPass::SetActorSpecularPower(actor, -1.0));
  EXPECT_FALSE(
    vtkBlinnPhongPass::SetActorSpecularPower(actor, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(actorCatcher->Errors.size(), 2u);
  EXPECT_TRUE(vtkBlinnPhongPass::SetActorSpecularPower(actor, 500.0));
  EXPECT_EQ(actor->GetPropertyKeys()->Get(vtkBlinnPhongPass::SPECULAR_POWER()), 500.0);
  vtkBlinnPhongPass::RemoveActorSpecularPower(actor);
  EXPECT_FALSE(actor->GetPropertyKeys()->Has(vtkBlinnPhongPass::SPECULAR_POWER()));
}

//------------------------------------------------------------------------------
// 7. The mapper features that must keep working under every frequency: edges, point and cell
// scalars, back-face properties, opacity, meshes without normals, zero normals, lit lines.
namespace
{
class ErrorCounter : public vtkOutputWindow
{
public:
  static ErrorCounter* New()
  {
    ErrorCounter* r = new ErrorCounter;
    r->InitializeObjectBase();
    return r;
  }
  void DisplayErrorText(const char* t) override
  {
    ++this->Errors;
    std::cerr << "ERROR: " << t << "\n";
  }
  void DisplayWarningText(const char* t) override
  {
    ++this->Errors;
    std::cerr << "WARNING: " << t << "\n";
  }
  int Errors = 0;
};

struct Robust : public ::testing::TestWithParam<int>
{
  void SetUp() override
  {
    this->Previous = vtkOutputWindow::GetInstance();
    this->Previous->Register(nullptr);
    vtkOutputWindow::SetInstance(this->Counter);
  }
  void TearDown() override
  {
    vtkOutputWindow::SetInstance(this->Previous);
    this->Previous->UnRegister(nullptr);
    EXPECT_EQ(this->Counter->Errors, 0);
  }
  vtkNew<ErrorCounter> Counter;
  vtkOutputWindow* Previous = nullptr;
};

// Foreground pixel count and the number of distinct colours.
std::pair<int, size_t> Stats(const Image& img)
{
  int fg = 0;
  std::set<int> colours;
  for (int j = 0; j < img.H; ++j)
  {
    for (int i = 0; i < img.W; ++i)
    {
      if (!img.IsBackground(i, j))
      {
        ++fg;
        const unsigned char* p = img.At(i, j);
        colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
      }
    }
  }
  return { fg, colours.size() };
}
} // namespace

TEST_P(Robust, EdgesScalarsBackfacesOpacity)
{
  Scene scene(kSize, kSize);
  scene.Pass->SetFrequency(this->GetParam());
  vtkSmartPointer<vtkActor> sphere = AddSphere(scene);
  vtkSmartPointer<vtkPolyData> pd = vtkPolyData::SafeDownCast(sphere->GetMapper()->GetInput());

  // edges
  sphere->GetProperty()->EdgeVisibilityOn();
  sphere->GetProperty()->SetEdgeColor(0.0, 1.0, 0.0);
  Image img = scene.Render();
  int green = 0;
  for (int j = 0; j < kSize; ++j)
  {
    for (int i = 0; i < kSize; ++i)
    {
      const unsigned char* p = img.At(i, j);
      green += (p[1] > 150 && p[0] < 60 && p[2] < 60) ? 1 : 0;
    }
  }
  EXPECT_GT(green, 200) << "edges";
  EXPECT_GT(Stats(img).second, 20u) << "shaded with edges";
  sphere->GetProperty()->EdgeVisibilityOff();

  // point scalars
  vtkNew<vtkPolyData> colored;
  colored->ShallowCopy(pd);
  vtkNew<vtkUnsignedCharArray> pc;
  pc->SetNumberOfComponents(4);
  for (vtkIdType k = 0; k < pd->GetNumberOfPoints(); ++k)
  {
    pc->InsertNextTuple4(50 + (k * 37) % 200, 80 + (k * 11) % 170, 200, 255);
  }
  colored->GetPointData()->SetScalars(pc);
  vtkNew<vtkPolyDataMapper> cm;
  cm->SetInputData(colored);
  sphere->SetMapper(cm);
  img = scene.Render();
  EXPECT_GT(Stats(img).first, 5000) << "point scalars";
  sphere->GetProperty()->EdgeVisibilityOn();
  img = scene.Render();
  EXPECT_GT(Stats(img).first, 5000) << "point scalars and edges";
  sphere->GetProperty()->EdgeVisibilityOff();

  // cell scalars
  vtkNew<vtkPolyData> cellColored;
  cellColored->ShallowCopy(pd);
  vtkNew<vtkUnsignedCharArray> cc;
  cc->SetNumberOfComponents(3);
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    cc->InsertNextTuple3(100 + (c * 53) % 150, 200, 100);
  }
  cellColored->GetCellData()->SetScalars(cc);
  vtkNew<vtkPolyDataMapper> ccm;
  ccm->SetInputData(cellColored);
  ccm->SetScalarModeToUseCellData();
  sphere->SetMapper(ccm);
  img = scene.Render();
  EXPECT_GT(Stats(img).first, 5000) << "cell scalars";

  // back faces: clip the sphere open with a plane is more work; look inside a half sphere
  vtkNew<vtkSphereSource> half;
  half->SetThetaResolution(24);
  half->SetPhiResolution(16);
  half->SetStartPhi(90.0);
  half->SetEndPhi(180.0);
  vtkNew<vtkPolyDataMapper> hm;
  hm->SetInputConnection(half->GetOutputPort());
  sphere->SetMapper(hm);
  vtkNew<vtkProperty> back;
  back->SetDiffuseColor(0.0, 0.0, 1.0);
  back->SetAmbientColor(0.0, 0.0, 1.0);
  back->SetDiffuse(0.8);
  back->SetSpecular(0.0);
  sphere->SetBackfaceProperty(back);
  sphere->SetOrientation(-60.0, 0.0, 0.0);
  img = scene.Render();
  int blue = 0, warm = 0;
  for (int j = 0; j < kSize; ++j)
  {
    for (int i = 0; i < kSize; ++i)
    {
      const unsigned char* p = img.At(i, j);
      blue += (p[2] > 20 && p[0] == 0 && p[1] == 0) ? 1 : 0;
      warm += (p[0] > p[2] + 10) ? 1 : 0;
    }
  }
  EXPECT_GT(blue, 500) << "back faces use the back-face property";
  EXPECT_GT(warm, 500) << "front faces use the property";
  sphere->SetBackfaceProperty(nullptr);

  // opacity
  sphere->SetMapper(cm);
  sphere->SetOrientation(0.0, 0.0, 0.0);
  sphere->GetProperty()->SetOpacity(0.5);
  scene.Renderer->SetBackground(1.0, 1.0, 1.0);
  img = scene.Render();
  const unsigned char* c = img.At(kSize / 2, kSize / 2);
  EXPECT_GT(int(c[0]) + c[1] + c[2], 300) << "translucent over white";
  EXPECT_LT(int(c[0]) + c[1] + c[2], 3 * 255) << "translucent over white";
}

TEST_P(Robust, NoNormalsZeroNormalsAndLitLines)
{
  Scene scene(kSize, kSize);
  scene.Pass->SetFrequency(this->GetParam());
  vtkSmartPointer<vtkActor> sphere = AddSphere(scene);
  vtkSmartPointer<vtkPolyData> pd = vtkPolyData::SafeDownCast(sphere->GetMapper()->GetInput());

  // no normals at all
  vtkNew<vtkPolyData> bare;
  bare->ShallowCopy(pd);
  bare->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkPolyDataMapper> bm;
  bm->SetInputData(bare);
  sphere->SetMapper(bm);
  Image img = scene.Render();
  const Image bareImg = img;
  EXPECT_GT(Stats(img).first, 5000) << "no normals";
  EXPECT_GT(Stats(img).second, 20u) << "no normals, shaded";

  // zero-length normals: the fragment path falls back to the face normal, nothing is black
  vtkNew<vtkPolyData> zero;
  zero->DeepCopy(pd);
  vtkDataArray* nrm = zero->GetPointData()->GetNormals();
  for (vtkIdType k = 0; k < nrm->GetNumberOfTuples(); ++k)
  {
    nrm->SetTuple3(k, 0.0, 0.0, 0.0);
  }
  vtkNew<vtkPolyDataMapper> zm;
  zm->SetInputData(zero);
  sphere->SetMapper(zm);
  sphere->GetProperty()->SetAmbient(0.3);
  img = scene.Render();
  EXPECT_GT(Stats(img).first, 5000) << "zero normals";
  if (this->GetParam() == vtkBlinnPhongPass::FRAGMENT)
  {
    // both are the face normal per fragment (the mapper's dFdx normal, and the fallback)
    sphere->GetProperty()->SetAmbient(0.1);
    img = scene.Render();
    EXPECT_LT(MeanAbsDiff(img, bareImg), 0.5 / 255.0) << "zero normals fall back to face normals";
    sphere->GetProperty()->SetAmbient(0.3);
  }

  // lit lines (wireframe with normals) and lit points
  sphere->SetMapper(bm);
  sphere->GetProperty()->SetRepresentationToWireframe();
  img = scene.Render();
  EXPECT_GT(Stats(img).first, 300) << "wireframe";
  vtkNew<vtkPolyDataMapper> nm;
  nm->SetInputData(pd);
  sphere->SetMapper(nm);
  img = scene.Render();
  EXPECT_GT(Stats(img).first, 300) << "lit wireframe";
  sphere->GetProperty()->SetRepresentationToPoints();
  sphere->GetProperty()->SetPointSize(3.0);
  img = scene.Render();
  EXPECT_GT(Stats(img).first, 100) << "lit points";
  sphere->GetProperty()->SetRepresentationToSurface();
}

INSTANTIATE_TEST_SUITE_P(AllFrequencies, Robust,
  ::testing::Values(
    vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT));
