// SPDX-License-Identifier: BSD-3-Clause
// The study's float read-back (Examples/Study/vtkShadingStudyReadback.h): a flat-colour quad
// rendered through the RGBA32F framebuffer reads back as its colour exactly (as a float), with
// colours no 8-bit value represents, and the background as exactly 0. Needs a display (label
// "study;rendering"; run ctest under xvfb-run -a).
#include "vtkShadingStudyReadback.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

TEST(StudyFloatReadback, FlatQuadReadsBackItsColourExactly)
{
  const double colour[3] = { 0.3, 0.6180339887, 0.1234567 }; // none is k/255
  vtkNew<vtkPlaneSource> quad;                               // [-0.5, 0.5]^2 at z = 0
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(quad->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetAmbient(0.0);
  actor->GetProperty()->SetDiffuse(1.0);
  actor->GetProperty()->SetDiffuseColor(colour[0], colour[1], colour[2]);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.0, 0.0, 0.0);
  ren->AddActor(actor);
  ren->GetActiveCamera()->SetPosition(0.0, 0.0, 4.0); // the quad covers the middle of the view
  ren->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetMultiSamples(0);
  win->SetSize(64, 48);
  win->AddRenderer(ren);
  vtkShadingStudy::FloatReadback readback;
  readback.Wrap(ren, vtkNew<vtkRenderStepsPass>());
  win->Render();
  std::vector<float> rgb;
  int w = 0, h = 0;
  ASSERT_TRUE(readback.Read(win, rgb, w, h));
  ASSERT_EQ(w, 64);
  ASSERT_EQ(h, 48);
  ASSERT_EQ(rgb.size(), static_cast<size_t>(3 * w * h));
  long covered = 0, background = 0, other = 0;
  for (int p = 0; p < w * h; ++p)
  {
    const float* c = &rgb[3 * p];
    if (c[0] == static_cast<float>(colour[0]) && c[1] == static_cast<float>(colour[1]) &&
      c[2] == static_cast<float>(colour[2]))
    {
      ++covered;
    }
    else if (c[0] == 0.0f && c[1] == 0.0f && c[2] == 0.0f)
    {
      ++background;
    }
    else
    {
      ++other;
    }
  }
  EXPECT_EQ(other, 0); // no pixel is rounded (an 8-bit read-back would round every one)
  EXPECT_GT(covered, 100);
  EXPECT_GT(background, 100);
  // The middle pixel is the quad's.
  const float* mid = &rgb[3 * ((h / 2) * w + w / 2)];
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(mid[k], static_cast<float>(colour[k]));
    EXPECT_GT(std::abs(mid[k] * 255.0 - std::round(mid[k] * 255.0)), 1e-3);
  }
}
