// SPDX-License-Identifier: BSD-3-Clause
// Composite data through vtkCompositePolyDataMapper2 (what ParaView draws with): its poly-data
// blocks are in the ray-traced scene, so they cast and receive shadows and ambient occlusion as
// the same blocks drawn by separate actors do.
#include "vtkBlinnPhongPassTestScene.h"

#include "vtkCompositePolyDataMapper2.h"
#include "vtkCubeSource.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace vtkBlinnPhongTest;

namespace
{
// The blocks: a 4 x 4 ground (z = 0), a unit box on it and a sphere beside the box, triangles
// with point normals (the ground's and the sphere's) or without (the box's); with `strips`, the
// sphere's triangles as triangle strips.
std::vector<vtkSmartPointer<vtkPolyData>> Blocks(bool strips = false)
{
  std::vector<vtkSmartPointer<vtkPolyData>> blocks;
  blocks.push_back(MakeSquare(glm::dvec3(0.0), 2.0, 1.0, 48));
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(0.0, 0.0, 0.5);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0.8, 0.6, 0.4);
  sphere->SetRadius(0.3);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  for (vtkPolyDataAlgorithm* src : std::vector<vtkPolyDataAlgorithm*>{ cube, sphere })
  {
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputConnection(src->GetOutputPort());
    tri->Update();
    blocks.push_back(tri->GetOutput());
  }
  if (strips)
  {
    vtkNew<vtkStripper> stripper;
    stripper->SetInputData(blocks.back());
    stripper->Update();
    blocks.back() = stripper->GetOutput();
  }
  return blocks;
}

void SetMaterial(vtkActor* a)
{
  a->GetProperty()->SetAmbient(0.4);
  a->GetProperty()->SetDiffuse(0.8);
  a->GetProperty()->SetSpecular(0.0);
}

// A scene of `blocks`: those in `composite` (indices) drawn by one actor through a
// vtkCompositePolyDataMapper2 over a vtkMultiBlockDataSet, the others by one actor each.
Image Render(int frequency, const std::vector<vtkSmartPointer<vtkPolyData>>& blocks,
  const std::vector<size_t>& composite)
{
  Scene scene(160, 160);
  scene.Renderer->UseShadowsOn();
  scene.Renderer->SetAmbient(0.5, 0.5, 0.5);
  scene.Pass->SetAmbientOcclusionSamples(4);
  scene.Pass->SetFrequency(frequency);
  scene.LookAt(glm::dvec3(0.0, -3.0, 8.0), glm::dvec3(0.0));
  scene.AddLight(glm::dvec3(5.0, 0.5, 1.4), true, 30.0);
  vtkNew<vtkMultiBlockDataSet> mb;
  for (size_t k : composite) // the multiblock's order is the list's
  {
    mb->SetBlock(mb->GetNumberOfBlocks(), blocks[k]);
  }
  for (size_t k = 0; k < blocks.size(); ++k)
  {
    if (std::find(composite.begin(), composite.end(), k) != composite.end())
    {
      continue;
    }
    vtkSmartPointer<vtkActor> a = MakeActor(blocks[k]);
    SetMaterial(a);
    scene.Renderer->AddActor(a);
  }
  if (mb->GetNumberOfBlocks() > 0)
  {
    vtkNew<vtkCompositePolyDataMapper2> mapper;
    mapper->SetInputDataObject(mb);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> a;
    a->SetMapper(mapper);
    SetMaterial(a);
    scene.Renderer->AddActor(a);
  }
  return scene.Render();
}

// Largest channel difference (0..255) over the pixels where `keep(i, j)`.
template <typename Keep>
int MaxDiff(const Image& a, const Image& b, Keep keep)
{
  int worst = 0;
  for (int j = 0; j < a.H; ++j)
  {
    for (int i = 0; i < a.W; ++i)
    {
      for (int k = 0; k < 3 && keep(i, j); ++k)
      {
        worst = std::max(worst, std::abs(int(a.At(i, j)[k]) - int(b.At(i, j)[k])));
      }
    }
  }
  return worst;
}

int Shadowed(const Image& img)
{
  int n = 0;
  for (int j = 0; j < img.H; ++j)
  {
    for (int i = 0; i < img.W; ++i)
    {
      n += (!img.IsBackground(i, j) && img.At(i, j)[0] < 90) ? 1 : 0;
    }
  }
  return n;
}
}

// Every block in one composite actor gives the image of three separate actors at every
// frequency: at Fragment each pixel's visibility is traced wherever its block comes from; at Face
// and Vertex the blocks' values are found in the composite helper's numbering (its vertex buffer,
// its primitives counted with PrimitiveIDOffset), in whichever order the helper keeps its blocks.
TEST(Composite, BlocksMatchSeparateActorsAtEveryFrequency)
{
  for (bool strips : { false, true })
  {
    const auto blocks = Blocks(strips);
    for (int f :
      { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
    {
      const Image separate = Render(f, blocks, {});
      for (const std::vector<size_t>& composite :
        std::vector<std::vector<size_t>>{ { 0, 1, 2 }, { 2, 0, 1 }, { 0, 2 } })
      {
        const Image combined = Render(f, blocks, composite);
        const int diff = MaxDiff(separate, combined, [](int, int) { return true; });
        std::printf("%s%s: composite of %zu blocks (first %zu) vs separate actors, max difference"
                    " %d/255, %d dark pixels\n",
          vtkBlinnPhongPass::GetFrequencyAsString(f), strips ? " (sphere as strips)" : "",
          composite.size(), composite[0], diff, Shadowed(separate));
        EXPECT_GT(Shadowed(separate), 500); // the box's and the sphere's shadows are there
        EXPECT_LE(diff, 2);
      }
    }
  }
}

// A composite of one block is shaded, shadowed and occluded as the poly data itself, at every
// frequency (ParaView wraps every poly data in a one-block multiblock).
TEST(Composite, OneBlockMatchesItsPolyDataAtEveryFrequency)
{
  const auto blocks = Blocks();
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
  {
    const Image separate = Render(f, blocks, {});
    for (size_t k = 0; k < blocks.size(); ++k)
    {
      const Image combined = Render(f, blocks, { k });
      const int diff = MaxDiff(separate, combined, [](int, int) { return true; });
      std::printf("%s: block %zu as a one-block composite, max difference %d/255\n",
        vtkBlinnPhongPass::GetFrequencyAsString(f), k, diff);
      EXPECT_LE(diff, 2);
    }
  }
}

// A composite of several blocks casts its shadows at every frequency: the ground (a separate
// actor) away from the blocks' footprint is the same as with separate actors.
TEST(Composite, SeveralBlocksCastShadowsAtEveryFrequency)
{
  const auto blocks = Blocks();
  for (int f : { vtkBlinnPhongPass::FACE, vtkBlinnPhongPass::VERTEX, vtkBlinnPhongPass::FRAGMENT })
  {
    Scene probe(160, 160);
    probe.LookAt(glm::dvec3(0.0, -3.0, 8.0), glm::dvec3(0.0));
    const auto outside = [&probe](int i, int j)
    {
      const glm::dvec3 p = probe.Unproject(i, j, 0.0);
      return std::abs(p.x) < 2.0 && std::abs(p.y) < 2.0 && (p.x < -1.3 || p.y < -1.3);
    };
    const Image separate = Render(f, blocks, {});
    const Image combined = Render(f, blocks, { 1, 2 });
    int shadowedOutside = 0;
    for (int j = 0; j < separate.H; ++j)
    {
      for (int i = 0; i < separate.W; ++i)
      {
        shadowedOutside += (outside(i, j) && separate.At(i, j)[0] < 90) ? 1 : 0;
      }
    }
    const int diff = MaxDiff(separate, combined, outside);
    std::printf("%s: two-block composite, ground outside the footprint max difference %d/255"
                " (%d pixels of it in shadow)\n",
      vtkBlinnPhongPass::GetFrequencyAsString(f), diff, shadowedOutside);
    EXPECT_GT(shadowedOutside, 100);
    EXPECT_LE(diff, 2);
  }
}
