// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingStudyReadback.h"

#include "vtkFramebufferPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>

namespace vtkShadingStudy
{

FloatReadback::FloatReadback()
{
  this->Framebuffer->SetColorFormat(vtkTextureObject::Float32);
}

FloatReadback::~FloatReadback() = default;

void FloatReadback::Wrap(vtkRenderer* ren, vtkRenderPass* pass)
{
  this->Framebuffer->SetDelegatePass(pass);
  ren->SetPass(this->Framebuffer);
}

bool FloatReadback::Read(vtkRenderWindow* win, std::vector<float>& rgb, int& w, int& h)
{
  vtkTextureObject* tex = this->Framebuffer->GetColorTexture();
  if (!tex || !tex->GetHandle())
  {
    return false;
  }
  win->MakeCurrent();
  tex->Activate();
  GLint format = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
  w = static_cast<int>(tex->GetWidth());
  h = static_cast<int>(tex->GetHeight());
  std::vector<float> rgba(static_cast<size_t>(4) * w * h);
  if (format == GL_RGBA32F)
  {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, rgba.data());
  }
  tex->Deactivate();
  if (format != GL_RGBA32F)
  {
    return false;
  }
  rgb.resize(static_cast<size_t>(3) * w * h);
  for (size_t p = 0; p < static_cast<size_t>(w) * h; ++p)
  {
    for (int k = 0; k < 3; ++k)
    {
      rgb[3 * p + k] = std::min(1.0f, std::max(0.0f, rgba[4 * p + k]));
    }
  }
  return true;
}

} // namespace vtkShadingStudy
