// SPDX-License-Identifier: BSD-3-Clause
// Hidden back faces skipped in the pass's raster draws (SkipHiddenBackFaces): the images are
// pixel for pixel those of every triangle drawn, at every frequency, for spheres coarse and
// fine, a box and a moved, scaled and rotated actor, from many eyes; about half the triangles
// (or more, from near eyes) are skipped; the analysis runs once per mapper build (from the second
// frame); the mapper's own indices are back after each frame; and the draws that do not qualify
// skip nothing.
#include "vtkBlinnPhongPassTestScene.h"

#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkPlane.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVertexNormals.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>

using namespace vtkBlinnPhongTest;

namespace
{
vtkSmartPointer<vtkPolyData> Sphere(int theta, int phi, bool normals)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  sphere->SetRadius(0.8);
  sphere->GenerateNormalsOff();
  vtkNew<vtkVertexNormals> n;
  n->SetInputConnection(sphere->GetOutputPort());
  vtkAlgorithm* last = normals ? static_cast<vtkAlgorithm*>(n) : sphere;
  last->Update();
  vtkSmartPointer<vtkPolyData> pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(vtkPolyData::SafeDownCast(last->GetOutputDataObject(0)));
  return pd;
}

vtkSmartPointer<vtkPolyData> Box()
{
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(1.2);
  cube->SetYLength(0.7);
  cube->SetZLength(0.9);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(cube->GetOutputPort());
  tri->Update();
  return tri->GetOutput();
}

// The pixels of columns [i0, i1) whose RGBA differ between two images of the same size.
long DifferingPixels(const Image& a, const Image& b, int i0, int i1)
{
  long differ = 0;
  for (int j = 0; j < a.H; ++j)
  {
    for (int i = i0; i < i1; ++i)
    {
      differ += std::equal(a.At(i, j), a.At(i, j) + 4, b.At(i, j)) ? 0 : 1;
    }
  }
  return differ;
}

struct HiddenScene
{
  Scene S;
  vtkSmartPointer<vtkActor> Actor;
  HiddenScene(vtkPolyData* pd, int size)
    : S(size, size)
  {
    this->Actor = MakeActor(pd);
    this->Actor->GetProperty()->SetSpecular(0.5);
    this->Actor->GetProperty()->SetSpecularPower(40.0);
    this->Actor->GetProperty()->SetAmbient(0.1);
    this->S.Renderer->SetAmbient(0.3, 0.3, 0.3);
    this->S.Renderer->AddActor(this->Actor);
    this->S.AddLight(glm::dvec3(2.5, 2.0, 3.0), true, 6.0);
    this->S.AddLight(glm::dvec3(-3.0, 1.0, 2.5), true, 4.0);
    this->S.AddLight(glm::dvec3(0.3, -1.0, 1.0), false, 0.4);
  }
  /// Renders with the skip off, then on (twice: the analysis comes at the second frame).
  void Compare(const std::string& what, vtkIdType& skipped)
  {
    this->S.Pass->SkipHiddenBackFacesOff();
    const Image all = this->S.Render();
    EXPECT_EQ(this->S.Pass->GetNumberOfSkippedBackFacesLastFrame(), 0) << what;
    this->S.Pass->SkipHiddenBackFacesOn();
    this->S.Render();
    const Image some = this->S.Render();
    skipped = this->S.Pass->GetNumberOfSkippedBackFacesLastFrame();
    EXPECT_EQ(DifferingPixels(all, some, 0, all.W), 0) << what << ": pixels differ";
  }
};
}

TEST(HiddenFaces, SameImagesWithHalfTheTrianglesSkipped)
{
  struct Mesh
  {
    const char* Name;
    vtkSmartPointer<vtkPolyData> Data;
    double MinimumFraction; // of the triangles skipped from each eye
    bool Moved;
  };
  const Mesh meshes[] = { { "coarse sphere", Sphere(16, 9, false), 0.15, false },
    { "sphere with vertex normals", Sphere(120, 61, true), 0.4, false },
    { "moved sphere", Sphere(60, 31, true), 0.35, true }, { "box", Box(), 0.0, true } };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), far(2.2, 7.0);
  long views = 0;
  for (const Mesh& m : meshes)
  {
    for (int f :
      { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
    {
      HiddenScene h(m.Data, 131);
      h.S.Pass->SetFrequency(f);
      if (m.Moved)
      {
        h.Actor->SetScale(1.0, 0.7, 1.3);
        h.Actor->RotateX(20.0);
        h.Actor->RotateZ(-35.0);
        h.Actor->SetPosition(0.1, -0.2, 0.05);
      }
      for (int v = 0; v < 6; ++v, ++views)
      {
        glm::dvec3 d(u(rng), u(rng), u(rng));
        d = glm::normalize(d + glm::dvec3(0.0, 0.0, 1e-3));
        h.S.LookAt(far(rng) * d, 0.15 * glm::dvec3(u(rng), u(rng), u(rng)));
        vtkIdType skipped = 0;
        const std::string what = std::string(m.Name) + ", " +
          vtkBlinnPhongPass::GetFrequencyAsString(f) + ", view " + std::to_string(v);
        h.Compare(what, skipped);
        const double tris = static_cast<double>(m.Data->GetNumberOfPolys());
        EXPECT_GE(skipped, m.MinimumFraction * tris) << what;
        EXPECT_LT(skipped, 0.9 * tris) << what; // a near eye sees less than half
      }
      // One analysis for the mapper's one build, whatever the eyes.
      EXPECT_EQ(h.S.Pass->GetNumberOfBackFaceAnalyses(), 1) << m.Name;
    }
  }
  std::printf("%ld views compared pixel for pixel\n", views);
}

TEST(HiddenFaces, AnalysedOncePerBuildFromTheSecondFrame)
{
  vtkSmartPointer<vtkPolyData> pd = Sphere(40, 21, true);
  HiddenScene h(pd, 96);
  h.S.LookAt(glm::dvec3(0.5, 1.0, 4.0), glm::dvec3(0.0));
  h.S.Render();
  EXPECT_EQ(h.S.Pass->GetNumberOfBackFaceAnalyses(), 0);
  EXPECT_EQ(h.S.Pass->GetNumberOfSkippedBackFacesLastFrame(), 0);
  h.S.Render();
  EXPECT_EQ(h.S.Pass->GetNumberOfBackFaceAnalyses(), 1);
  const vtkIdType skipped = h.S.Pass->GetNumberOfSkippedBackFacesLastFrame();
  EXPECT_GT(skipped, pd->GetNumberOfPolys() / 3);
  // The camera orbits: selections change, the analysis stays.
  for (int k = 0; k < 4; ++k)
  {
    h.S.Renderer->GetActiveCamera()->Azimuth(30.0);
    h.S.Render();
    EXPECT_GT(h.S.Pass->GetNumberOfSkippedBackFacesLastFrame(), 0);
  }
  EXPECT_EQ(h.S.Pass->GetNumberOfBackFaceAnalyses(), 1);
  // New geometry: nothing skipped on its first frame, analysed again at its second.
  vtkSmartPointer<vtkPolyData> finer = Sphere(50, 26, true);
  vtkPolyDataMapper::SafeDownCast(h.Actor->GetMapper())->SetInputData(finer);
  h.S.Render();
  EXPECT_EQ(h.S.Pass->GetNumberOfSkippedBackFacesLastFrame(), 0);
  h.S.Render();
  EXPECT_EQ(h.S.Pass->GetNumberOfBackFaceAnalyses(), 2);
  EXPECT_GT(h.S.Pass->GetNumberOfSkippedBackFacesLastFrame(), finer->GetNumberOfPolys() / 3);
}

// The mapper's own triangles are back after the pass's frame: a second renderer of the same
// window, without the pass and with its eye inside the sphere, drawing the same mapper after
// the pass's renderer, sees what it sees with a mapper of its own.
TEST(HiddenFaces, MapperIndicesRestoredAfterEachFrame)
{
  vtkSmartPointer<vtkPolyData> pd = Sphere(48, 25, true);
  Image right[2];
  for (int own = 0; own < 2; ++own)
  {
    HiddenScene h(pd, 96);
    h.S.Window->SetSize(192, 96);
    h.S.Renderer->SetViewport(0.0, 0.0, 0.5, 1.0);
    h.S.LookAt(glm::dvec3(0.5, 1.0, 4.0), glm::dvec3(0.0));
    vtkNew<vtkRenderer> stock;
    stock->SetViewport(0.5, 0.0, 1.0, 1.0);
    stock->AutomaticLightCreationOff();
    vtkNew<vtkLight> lamp;
    lamp->SetLightTypeToSceneLight();
    lamp->SetPositional(true);
    lamp->SetConeAngle(180.0);
    lamp->SetPosition(0.0, 0.0, 0.0);
    stock->AddLight(lamp);
    vtkSmartPointer<vtkActor> actor = own ? MakeActor(pd) : vtkSmartPointer<vtkActor>::New();
    if (!own)
    {
      actor->SetMapper(h.Actor->GetMapper());
    }
    actor->SetProperty(h.Actor->GetProperty()); // (a mapper rebuilds for another property)
    stock->AddActor(actor);
    stock->GetActiveCamera()->SetPosition(0.0, 0.0, 0.3);
    stock->GetActiveCamera()->SetFocalPoint(0.0, 0.0, -1.0);
    stock->GetActiveCamera()->SetClippingRange(0.01, 10.0);
    h.S.Window->AddRenderer(stock);
    for (int k = 0; k < 3; ++k)
    {
      right[own] = h.S.Render();
    }
    EXPECT_GT(h.S.Pass->GetNumberOfSkippedBackFacesLastFrame(), 0) << own;
  }
  EXPECT_EQ(DifferingPixels(right[0], right[1], 96, 192), 0); // the stock renderer's half
  EXPECT_FALSE(right[0].IsBackground(144, 48));               // the sphere's inside is drawn
}

TEST(HiddenFaces, DrawsThatDoNotQualifySkipNothing)
{
  struct Case
  {
    const char* Name;
    void (*Set)(HiddenScene&);
  };
  const Case cases[] = {
    { "translucent", [](HiddenScene& h) { h.Actor->GetProperty()->SetOpacity(0.5); } },
    { "wireframe", [](HiddenScene& h) { h.Actor->GetProperty()->SetRepresentationToWireframe(); } },
    { "front faces culled", [](HiddenScene& h) { h.Actor->GetProperty()->FrontfaceCullingOn(); } },
    { "eye inside",
      [](HiddenScene& h) { h.S.LookAt(glm::dvec3(0.1, 0.0, 0.3), glm::dvec3(0.0, 0.0, -1.0)); } },
    { "parallel camera",
      [](HiddenScene& h) { h.S.LookAt(glm::dvec3(0.5, 1.0, 4.0), glm::dvec3(0.0), true); } },
    { "clipping plane",
      [](HiddenScene& h)
      {
        vtkNew<vtkPlane> plane;
        plane->SetNormal(0.3, 1.0, 0.2);
        h.Actor->GetMapper()->AddClippingPlane(plane);
      } },
    { "open mesh",
      [](HiddenScene& h)
      {
        vtkNew<vtkSphereSource> cap;
        cap->SetThetaResolution(40);
        cap->SetPhiResolution(21);
        cap->SetEndPhi(150.0);
        cap->Update();
        vtkPolyDataMapper::SafeDownCast(h.Actor->GetMapper())->SetInputData(cap->GetOutput());
      } },
    { "skip off", [](HiddenScene& h) { h.S.Pass->SkipHiddenBackFacesOff(); } },
  };
  for (const Case& c : cases)
  {
    vtkSmartPointer<vtkPolyData> pd = Sphere(40, 21, true);
    HiddenScene h(pd, 96);
    h.S.LookAt(glm::dvec3(0.5, 1.0, 4.0), glm::dvec3(0.0));
    c.Set(h);
    for (int k = 0; k < 3; ++k)
    {
      h.S.Render();
      EXPECT_EQ(h.S.Pass->GetNumberOfSkippedBackFacesLastFrame(), 0) << c.Name;
    }
  }
}

// With shadows every frequency skips: Vertex and Fragment read their visibility per vertex and
// per pixel; Face reads it by gl_PrimitiveID, so its skipped triangles stay in place,
// degenerate. Cell colours (read by gl_PrimitiveID too) are skipped in place as well. The
// images are the same either way.
TEST(HiddenFaces, ShadowsAndCellColoursAtEveryFrequency)
{
  for (int cells = 0; cells < 2; ++cells)
  {
    for (int f :
      { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
    {
      vtkSmartPointer<vtkPolyData> pd = Sphere(60, 31, true);
      if (cells)
      {
        vtkNew<vtkUnsignedCharArray> colours;
        colours->SetNumberOfComponents(3);
        colours->SetName("cell colours");
        for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
        {
          colours->InsertNextTuple3(50 + (c * 37) % 200, 80 + (c * 11) % 170, 200 - (c % 150));
        }
        pd->GetCellData()->SetScalars(colours);
      }
      HiddenScene h(pd, 120);
      if (cells)
      {
        h.Actor->GetMapper()->ScalarVisibilityOn();
        h.Actor->GetMapper()->SetScalarModeToUseCellData();
      }
      vtkSmartPointer<vtkActor> ground = MakeActor(Sphere(24, 13, false));
      ground->SetPosition(0.9, -0.6, -1.2);
      h.S.Renderer->AddActor(ground);
      h.S.Renderer->SetUseShadows(!cells);
      h.S.Pass->SetFrequency(f);
      h.S.LookAt(glm::dvec3(1.0, 1.5, 4.5), glm::dvec3(0.0));
      vtkIdType skipped = 0;
      const std::string what = std::string(cells ? "cell colours, " : "shadows, ") +
        vtkBlinnPhongPass::GetFrequencyAsString(f);
      h.Compare(what, skipped);
      EXPECT_EQ(std::string(h.S.Pass->GetShaderVariantKey()).find(" shadows") != std::string::npos,
        cells == 0)
        << what;
      EXPECT_EQ(h.S.Pass->GetNumberOfBVHBuilds(), cells ? 0 : 1) << what;
      EXPECT_GT(skipped, 1000) << what;
    }
  }
}
