// SPDX-License-Identifier: BSD-3-Clause
// vtkBlinnPhongPass and geometry shaders (issues 14 and 16): Face frequency of a stock
// vtkOpenGLPolyDataMapper needs none (its fragment shader reads its triangle through
// gl_PrimitiveID), so it rasterizes exactly as stock VTK does; the paths that still need one
// (Vertex frequency without point normals, Face of other mappers) give a vtkErrorMacro of the
// pass and Fragment shading where the context has none (simulated through the builder's hook).
#include "vtkBlinnPhongPassTestScene.h"
#include "vtkBlinnPhongShaderBuilder.h"
#include "vtkShadingTestUtilities.h"

#include "vtkCellData.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

using namespace vtkBlinnPhongTest;

namespace
{
class ProgramSources : public vtkOpenGLPolyDataMapper
{
public:
  /// The geometry shader source of the mapper's triangle program ("" without one).
  static std::string GeometrySource(vtkOpenGLPolyDataMapper* m)
  {
    vtkShaderProgram* p = (m->*(&ProgramSources::Primitives))[PrimitiveTris].Program;
    return p && p->GetGeometryShader() ? p->GetGeometryShader()->GetSource() : std::string();
  }
  static bool HasProgram(vtkOpenGLPolyDataMapper* m)
  {
    return (m->*(&ProgramSources::Primitives))[PrimitiveTris].Program != nullptr;
  }
};

// The simulation is process-wide: switched off again whatever a test does.
struct NoGeometryShaders
{
  NoGeometryShaders() { vtkBlinnPhongShaderBuilder::SimulateNoGeometryShaders(true); }
  ~NoGeometryShaders() { vtkBlinnPhongShaderBuilder::SimulateNoGeometryShaders(false); }
};

// A lit sphere (point normals with `normals`) at the given frequency; returns its actor.
vtkSmartPointer<vtkActor> LitSphere(Scene& scene, int frequency, bool normals)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(8);
  sphere->SetGenerateNormals(normals);
  sphere->Update();
  vtkSmartPointer<vtkActor> actor = MakeActor(sphere->GetOutput());
  actor->GetProperty()->SetColor(0.8, 0.5, 0.3);
  actor->GetProperty()->SetAmbient(0.1);
  actor->GetProperty()->SetDiffuse(0.7);
  actor->GetProperty()->SetSpecular(0.8);
  actor->GetProperty()->SetSpecularPower(30.0);
  scene.Renderer->AddActor(actor);
  scene.Renderer->SetAmbient(0.2, 0.2, 0.2);
  scene.LookAt(glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0));
  scene.AddLight(glm::dvec3(1.0, 1.5, 3.0), true, 6.0);
  scene.Pass->SetFrequency(frequency);
  return actor;
}

vtkOpenGLPolyDataMapper* MapperOf(vtkActor* actor)
{
  return vtkOpenGLPolyDataMapper::SafeDownCast(actor->GetMapper());
}

int MaxDiff(const Image& a, const Image& b)
{
  int worst = 0;
  for (size_t k = 0; k < a.RGBA.size(); ++k)
  {
    worst = std::max(worst, std::abs(int(a.RGBA[k]) - int(b.RGBA[k])));
  }
  return worst;
}
}

// Face of a stock mapper builds no geometry shader, and every pixel (triangle edges included)
// has the colour of the triangle stock VTK rasterizes there: each triangle of VTK's own id image
// is exactly one colour of the Face image.
TEST(GeometryShaders, FaceNeedsNoneAndRasterizesAsStockVTK)
{
  Scene scene(200, 200);
  vtkSmartPointer<vtkActor> actor = LitSphere(scene, vtkBlinnPhongPass::FACE, true);
  const Image shaded = scene.Render();
  ASSERT_TRUE(ProgramSources::HasProgram(MapperOf(actor)));
  EXPECT_EQ(ProgramSources::GeometrySource(MapperOf(actor)), "");

  // The id image: each cell a unique flat colour, no lighting, no pass.
  vtkPolyData* pd = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
  vtkNew<vtkPolyData> ids;
  ids->ShallowCopy(pd);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  ASSERT_LT(ids->GetNumberOfCells(), 250);
  for (vtkIdType c = 0; c < ids->GetNumberOfCells(); ++c)
  {
    colors->InsertNextTuple3(static_cast<double>(c + 1), 0.0, 0.0);
  }
  ids->GetCellData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> idMapper;
  idMapper->SetInputData(ids);
  idMapper->SetScalarModeToUseCellData();
  idMapper->SetColorModeToDirectScalars();
  actor->SetMapper(idMapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  scene.UsePass(false);
  const Image idImg = scene.Render();

  std::map<int, std::map<int, int>> coloursOf; // id -> (packed colour -> pixels)
  int covered = 0;
  for (int j = 0; j < idImg.H; ++j)
  {
    for (int i = 0; i < idImg.W; ++i)
    {
      const int id = idImg.At(i, j)[0];
      EXPECT_EQ(id == 0, shaded.IsBackground(i, j)) << "coverage differs at " << i << "," << j;
      if (id == 0)
      {
        continue;
      }
      const unsigned char* p = shaded.At(i, j);
      ++coloursOf[id][(p[0] << 16) | (p[1] << 8) | p[2]];
      ++covered;
    }
  }
  EXPECT_GT(covered, 3000);
  EXPECT_GT(coloursOf.size(), 40u);
  for (const auto& t : coloursOf)
  {
    EXPECT_EQ(t.second.size(), 1u) << "triangle " << t.first - 1 << " has several colours";
  }
}

// Without geometry shaders Face of a stock mapper is unchanged: the same image, no error.
TEST(GeometryShaders, FaceWithoutGeometryShadersIsUnchanged)
{
  Scene reference(160, 160);
  LitSphere(reference, vtkBlinnPhongPass::FACE, true);
  const Image expected = reference.Render();

  NoGeometryShaders simulated;
  Scene scene(160, 160);
  vtkNew<vtkShadingTest::MessageCatcher> catcher;
  catcher->Watch(scene.Pass);
  vtkSmartPointer<vtkActor> actor = LitSphere(scene, vtkBlinnPhongPass::FACE, true);
  const Image img = scene.Render();
  EXPECT_TRUE(catcher->Errors.empty());
  EXPECT_EQ(ProgramSources::GeometrySource(MapperOf(actor)), "");
  EXPECT_EQ(MaxDiff(img, expected), 0);
}

// Vertex frequency without point normals needs a geometry shader (the face normal at each
// vertex): without one, a vtkErrorMacro of the pass, and the prop is shaded at Fragment
// frequency (the same image as Fragment frequency), not left black or unlit.
TEST(GeometryShaders, MissingGeometryShadersGiveAnErrorAndFragmentShading)
{
  Scene with(160, 160);
  vtkSmartPointer<vtkActor> gsActor = LitSphere(with, vtkBlinnPhongPass::VERTEX, false);
  const Image vertexImg = with.Render();
  EXPECT_NE(ProgramSources::GeometrySource(MapperOf(gsActor)), "");

  Scene fragment(160, 160);
  LitSphere(fragment, vtkBlinnPhongPass::FRAGMENT, false);
  const Image expected = fragment.Render();
  ASSERT_GT(MaxDiff(vertexImg, expected), 0); // the two frequencies differ on this sphere

  NoGeometryShaders simulated;
  Scene scene(160, 160);
  vtkNew<vtkShadingTest::MessageCatcher> catcher;
  catcher->Watch(scene.Pass);
  vtkSmartPointer<vtkActor> actor = LitSphere(scene, vtkBlinnPhongPass::VERTEX, false);
  const Image img = scene.Render();
  ASSERT_EQ(catcher->Errors.size(), 1u);
  EXPECT_TRUE(catcher->ErrorContains("no geometry shaders"));
  EXPECT_EQ(ProgramSources::GeometrySource(MapperOf(actor)), "");
  EXPECT_EQ(MaxDiff(img, expected), 0);
  scene.Render(); // the fallback is built once: no error per frame
  EXPECT_EQ(catcher->Errors.size(), 1u);
}
