// SPDX-License-Identifier: BSD-3-Clause
/**
 * The study's float read-back: a vtkFramebufferPass with an RGBA32F colour texture
 * (vtkTextureObject::Float32) wraps a renderer's pass, so the frame is rendered into floats
 * (gl_FragData[0] is never rounded to 8 bits); after vtkRenderWindow::Render() the colour texture
 * is read with glGetTexImage(GL_RGBA, GL_FLOAT) and clamped to [0, 1] (what a display shows).
 * The framebuffer pass blits its texture to the window, so the window's 8-bit pixels stay
 * readable too.
 */
#ifndef vtkShadingStudyReadback_h
#define vtkShadingStudyReadback_h

#include "vtkNew.h"

#include <vector>

class vtkFramebufferPass;
class vtkRenderPass;
class vtkRenderWindow;
class vtkRenderer;

namespace vtkShadingStudy
{

/// A float framebuffer around one renderer's pass.
class FloatReadback
{
public:
  FloatReadback();
  ~FloatReadback();
  FloatReadback(const FloatReadback&) = delete;
  FloatReadback& operator=(const FloatReadback&) = delete;

  /// Sets `ren`'s pass to a float framebuffer pass that renders `pass` into its RGBA32F texture.
  void Wrap(vtkRenderer* ren, vtkRenderPass* pass);

  /// After `win`->Render(): the float colour texture as RGB in [0, 1] (3 floats per pixel,
  /// bottom row first, as vtkRenderWindow::GetPixelData orders them) and its size. False when
  /// the texture does not exist or is not RGBA32F.
  bool Read(vtkRenderWindow* win, std::vector<float>& rgb, int& w, int& h);

  /// The name of this read-back in results.csv's `readback` column: "float32".
  static const char* Name() { return "float32"; }

private:
  vtkNew<vtkFramebufferPass> Framebuffer;
};

} // namespace vtkShadingStudy

#endif
