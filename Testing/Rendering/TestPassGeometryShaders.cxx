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
#include "vtkPointData.h"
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

// A lit sphere (point normals with `normals`; theta x (theta/2 + 2)) at the given frequency.
vtkSmartPointer<vtkActor> LitSphere(
  Scene& scene, int frequency, bool normals, int theta = 12, bool scalars = false)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(theta / 2 + 2);
  sphere->SetGenerateNormals(normals);
  sphere->Update();
  vtkPolyData* pd = sphere->GetOutput();
  if (scalars) // point colours (RGBA8): Face shades each triangle with their mean
  {
    vtkNew<vtkUnsignedCharArray> c;
    c->SetNumberOfComponents(3);
    for (vtkIdType k = 0; k < pd->GetNumberOfPoints(); ++k)
    {
      c->InsertNextTuple3(60.0 + (k * 37) % 190, 60.0 + (k * 91) % 190, 200.0);
    }
    pd->GetPointData()->SetScalars(c);
  }
  vtkSmartPointer<vtkActor> actor = MakeActor(pd);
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

// A lit sphere rendered without geometry shaders (simulated), the pass's errors caught.
struct WithoutGeometryShaders
{
  WithoutGeometryShaders(int size, int frequency, bool normals, bool scalars = false)
    : View(size, size)
  {
    this->Catcher->Watch(this->View.Pass);
    this->Actor = LitSphere(this->View, frequency, normals, 12, scalars);
    this->Img = this->View.Render();
  }
  NoGeometryShaders Simulated; // first: on before the scene renders
  Scene View;
  vtkNew<vtkShadingTest::MessageCatcher> Catcher;
  vtkSmartPointer<vtkActor> Actor;
  Image Img;
};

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

// The id image of stock VTK (no pass): each cell of the actor's mesh a flat red level c + 1.
Image IdImage(Scene& scene, vtkActor* actor)
{
  vtkPolyData* pd = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
  vtkNew<vtkPolyData> ids;
  ids->ShallowCopy(pd);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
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
  return scene.Render();
}

// id -> (packed colour -> pixels) of `img` over the pixels of the id image; with `interior`,
// only pixels whose 3 x 3 neighbourhood has one id.
std::map<int, std::map<int, int>> ColoursPerTriangle(
  const Image& ids, const Image& img, bool interior)
{
  std::map<int, std::map<int, int>> out;
  for (int j = 1; j + 1 < ids.H; ++j)
  {
    for (int i = 1; i + 1 < ids.W; ++i)
    {
      const int id = ids.At(i, j)[0];
      bool inside = id != 0;
      for (int d = 0; d < 9 && inside && interior; ++d)
      {
        inside = ids.At(i + d % 3 - 1, j + d / 3 - 1)[0] == id;
      }
      if (inside)
      {
        const unsigned char* p = img.At(i, j);
        ++out[id][(p[0] << 16) | (p[1] << 8) | p[2]];
      }
    }
  }
  return out;
}
}

// Without geometry shaders, Face of a stock mapper reads its triangle in the fragment shader:
// no error, no geometry shader, every pixel (triangle edges included) the colour of the
// triangle stock VTK rasterizes there, one colour per triangle, and the geometry shader's colour
// of that triangle (within rounding).
void CheckFaceWithoutGeometryShaders(bool scalars)
{
  Scene reference(200, 200);
  vtkSmartPointer<vtkActor> gsActor =
    LitSphere(reference, vtkBlinnPhongPass::FACE, true, 12, scalars);
  const Image withGS = reference.Render();
  EXPECT_NE(ProgramSources::GeometrySource(MapperOf(gsActor)), ""); // 96 triangles, 40000 px

  WithoutGeometryShaders run(200, vtkBlinnPhongPass::FACE, true, scalars);
  const Image& shaded = run.Img;
  EXPECT_TRUE(run.Catcher->Errors.empty());
  ASSERT_TRUE(ProgramSources::HasProgram(MapperOf(run.Actor)));
  EXPECT_EQ(ProgramSources::GeometrySource(MapperOf(run.Actor)), "");

  const Image ids = IdImage(run.View, run.Actor);
  int covered = 0;
  for (int j = 0; j < ids.H; ++j)
  {
    for (int i = 0; i < ids.W; ++i)
    {
      EXPECT_EQ(ids.At(i, j)[0] == 0, shaded.IsBackground(i, j)) << "coverage at " << i << "," << j;
      covered += ids.At(i, j)[0] != 0;
    }
  }
  EXPECT_GT(covered, 3000);
  const auto all = ColoursPerTriangle(ids, shaded, false);
  const auto gsInterior = ColoursPerTriangle(ids, withGS, true);
  EXPECT_GT(all.size(), 40u);
  for (const auto& t : all)
  {
    ASSERT_EQ(t.second.size(), 1u) << "triangle " << t.first - 1 << " has several colours";
    const int c = t.second.begin()->first;
    auto g = gsInterior.find(t.first);
    if (g == gsInterior.end())
    {
      continue; // no interior pixel
    }
    for (const auto& gc : g->second)
    {
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_LE(std::abs(((c >> (8 * k)) & 255) - ((gc.first >> (8 * k)) & 255)), 1)
          << "triangle " << t.first - 1;
      }
    }
  }
}

TEST(GeometryShaders, FaceWithoutGeometryShadersRasterizesAsStockVTK)
{
  CheckFaceWithoutGeometryShaders(false);
}

// The same with point colours: each triangle the mean of its vertices' colours, read by the
// fragment shader from the mapper's colour VBO.
TEST(GeometryShaders, FaceWithoutGeometryShadersWithPointColours)
{
  CheckFaceWithoutGeometryShaders(true);
}

// With geometry shaders, Face reads its triangle in the fragment shader only where triangles
// outnumber the viewport's pixels (there it costs least); elsewhere the geometry shader.
TEST(GeometryShaders, FaceReadsItsTriangleWhereTrianglesOutnumberPixels)
{
  for (int size : { 64, 256 })
  {
    Scene scene(size, size);
    vtkSmartPointer<vtkActor> actor = LitSphere(scene, vtkBlinnPhongPass::FACE, true, 100);
    scene.Render(); // 10000 triangles: more than 64 x 64 pixels, fewer than 256 x 256
    ASSERT_TRUE(ProgramSources::HasProgram(MapperOf(actor)));
    EXPECT_EQ(ProgramSources::GeometrySource(MapperOf(actor)).empty(), size == 64) << size;
  }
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

  WithoutGeometryShaders run(160, vtkBlinnPhongPass::VERTEX, false);
  ASSERT_EQ(run.Catcher->Errors.size(), 1u);
  EXPECT_TRUE(run.Catcher->ErrorContains("no geometry shaders"));
  EXPECT_EQ(ProgramSources::GeometrySource(MapperOf(run.Actor)), "");
  EXPECT_EQ(MaxDiff(run.Img, expected), 0);
  run.View.Render(); // the fallback is built once: no error per frame
  EXPECT_EQ(run.Catcher->Errors.size(), 1u);
}
