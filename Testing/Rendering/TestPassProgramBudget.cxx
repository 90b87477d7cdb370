// SPDX-License-Identifier: BSD-3-Clause
// The pass's budget of compiled shader programs (SetMaximumShaderPrograms): programs of other
// scene plans beyond the budget give back their GL program after a frame, and a plan used again
// is compiled again and renders the same image bit for bit.
#include "vtkBlinnPhongPassTestScene.h"
#include "vtkShadingTestUtilities.h"

#include "vtkSphereSource.h"
#include "vtk_glew.h"

#include <gtest/gtest.h>

#include <vector>

using namespace vtkBlinnPhongTest;

namespace
{
// Plan k: k + 1 point lights (a new shader variant each), with AO from the third on.
void Configure(Scene& scene, int k)
{
  scene.Renderer->RemoveAllLights();
  for (int i = 0; i <= k % 3; ++i)
  {
    scene.AddLight(glm::dvec3(2.0 - 2.0 * i, 2.0, 3.0), true, 9.0);
  }
  scene.Pass->SetAmbientOcclusionSamples(k >= 3 ? 2 : 0);
  scene.Renderer->SetUseShadows(k >= 3);
}
}

TEST(ProgramBudget, ProgramsBeyondTheBudgetAreReleasedAndCompiledAgainUnchanged)
{
  Scene scene(96, 96);
  scene.LookAt(glm::dvec3(0.0, 0.0, 4.0), glm::dvec3(0.0));
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->Update();
  scene.Renderer->AddActor(MakeActor(sphere->GetOutput()));
  vtkBlinnPhongPass* pass = scene.Pass;
  EXPECT_EQ(pass->GetMaximumShaderPrograms(), 64);
  pass->SetMaximumShaderPrograms(1);

  const int plans = 6;
  std::vector<Image> first;
  for (int k = 0; k < plans; ++k)
  {
    Configure(scene, k);
    first.push_back(scene.Render());
  }
  const vtkIdType released = pass->GetNumberOfShaderProgramsReleased();
  EXPECT_GE(released, plans - 1); // each plan's program went when the next plan drew
  // The last plan again, right after a release (which unbinds GL's program): it is bound again.
  while (glGetError() != GL_NO_ERROR)
  {
  }
  const Image same = scene.Render();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_TRUE(same.RGBA == first.back().RGBA);
  for (int k = 0; k < plans; ++k)
  {
    Configure(scene, k);
    const Image again = scene.Render();
    EXPECT_TRUE(again.RGBA == first[k].RGBA) << "plan " << k;
  }
  EXPECT_GE(pass->GetNumberOfShaderProgramsReleased(), released + plans - 1);

  // Within the budget nothing is released.
  pass->SetMaximumShaderPrograms(64);
  const vtkIdType before = pass->GetNumberOfShaderProgramsReleased();
  for (int k = 0; k < plans; ++k)
  {
    Configure(scene, k);
    scene.Render();
  }
  EXPECT_EQ(pass->GetNumberOfShaderProgramsReleased(), before);

  vtkNew<vtkShadingTest::MessageCatcher> errors;
  errors->Watch(pass);
  pass->SetMaximumShaderPrograms(0);
  EXPECT_EQ(errors->Errors.size(), 1u);
  EXPECT_EQ(pass->GetMaximumShaderPrograms(), 64);
}
