// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBlinnPhongVisibilityTexture.h"

#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSetGet.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>

//------------------------------------------------------------------------------
vtkBlinnPhongVisibilityTexture::vtkBlinnPhongVisibilityTexture() = default;
vtkBlinnPhongVisibilityTexture::~vtkBlinnPhongVisibilityTexture() = default;

//------------------------------------------------------------------------------
bool vtkBlinnPhongVisibilityTexture::Holds(
  vtkOpenGLRenderWindow* win, const std::vector<float>* data, unsigned long long stamp) const
{
  return this->Texture && this->Texture->GetContext() == win && this->Data == data &&
    this->Stamp == stamp;
}

//------------------------------------------------------------------------------
bool vtkBlinnPhongVisibilityTexture::Upload(vtkOpenGLRenderWindow* win,
  const std::vector<float>& data, unsigned long long stamp, long long limit, const char* what,
  const char* consequence, vtkObject* owner)
{
  // The limits first: a lower one than when the texture was filled makes it unusable.
  GLint maxTexels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
  const long long most = limit > 0 ? std::min<long long>(limit, maxTexels) : maxTexels;
  if (data.size() > static_cast<size_t>(std::max(0LL, most)))
  {
    vtkErrorWithObjectMacro(owner, << what << " needs " << data.size()
                                   << " values, more than this OpenGL's buffer textures hold ("
                                   << most << "); " << consequence);
    return false;
  }
  if (this->Holds(win, &data, stamp))
  {
    return true;
  }
  if (!this->Buffer)
  {
    this->Buffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->Buffer->SetType(vtkOpenGLBufferObject::TextureBuffer);
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Deactivate();
  this->Data = nullptr;
  if (this->Texture->GetContext() == win && this->Size == data.size() && this->Buffer->Bind())
  {
    // The same size in the same context: the buffer's storage is rewritten in place (no new
    // allocation, and the texture stays attached to it).
    glBufferSubData(
      GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data());
    this->Buffer->Release();
    this->Data = &data;
    this->Stamp = stamp;
    return true;
  }
  this->Size = 0;
  this->Texture->SetContext(win);
  if (!this->Buffer->Upload(data, vtkOpenGLBufferObject::TextureBuffer) ||
    !this->Texture->CreateTextureBuffer(
      static_cast<unsigned int>(data.size()), 1, VTK_FLOAT, this->Buffer))
  {
    vtkErrorWithObjectMacro(
      owner, << "Could not upload " << what << " (" << data.size() << " values); " << consequence);
    return false;
  }
  this->Data = &data;
  this->Stamp = stamp;
  this->Size = data.size();
  return true;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongVisibilityTexture::Activate()
{
  if (this->Texture && !this->Active)
  {
    this->Texture->Activate();
    this->Active = true;
  }
}

void vtkBlinnPhongVisibilityTexture::Deactivate()
{
  if (this->Active)
  {
    this->Texture->Deactivate();
    this->Active = false;
  }
}

int vtkBlinnPhongVisibilityTexture::GetTextureUnit() const
{
  return this->Active ? this->Texture->GetTextureUnit() : -1;
}

vtkOpenGLRenderWindow* vtkBlinnPhongVisibilityTexture::GetContext() const
{
  return this->Texture ? this->Texture->GetContext() : nullptr;
}

//------------------------------------------------------------------------------
void vtkBlinnPhongVisibilityTexture::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Deactivate();
  this->Data = nullptr;
  this->Size = 0;
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(w);
  }
  if (this->Buffer)
  {
    this->Buffer->ReleaseGraphicsResources();
  }
}
