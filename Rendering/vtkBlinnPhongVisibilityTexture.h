// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongVisibilityTexture
 * @brief   A float buffer texture of visibility values that the rewritten shaders texelFetch:
 *          uploaded only when its values changed, checked against GL_MAX_TEXTURE_BUFFER_SIZE.
 *
 * The visibility stage's frame buffer is one; a composite data set's helper that numbers its
 * blocks its own way has another (vtkBlinnPhongCompositeLayout). Private to the pass (not
 * installed).
 */
#ifndef vtkBlinnPhongVisibilityTexture_h
#define vtkBlinnPhongVisibilityTexture_h

#include "vtkSmartPointer.h"

#include <vector>

class vtkObject;
class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkBlinnPhongVisibilityTexture
{
public:
  vtkBlinnPhongVisibilityTexture();
  ~vtkBlinnPhongVisibilityTexture();

  /// Whether the texture holds `data` as of `stamp` in `win`'s context.
  bool Holds(
    vtkOpenGLRenderWindow* win, const std::vector<float>* data, unsigned long long stamp) const;
  /// Uploads `data` (known by its address and `stamp`) unless the texture holds it already; at
  /// most `limit` values (> 0) and GL_MAX_TEXTURE_BUFFER_SIZE. `what` names the buffer in the
  /// error `owner` reports (`consequence` follows it).
  bool Upload(vtkOpenGLRenderWindow* win, const std::vector<float>& data, unsigned long long stamp,
    long long limit, const char* what, const char* consequence, vtkObject* owner);
  /// Binds it to a texture unit until Deactivate().
  void Activate();
  void Deactivate();
  bool IsActive() const { return this->Active; }
  int GetTextureUnit() const;
  vtkOpenGLRenderWindow* GetContext() const;
  /// The next Upload uploads whatever it is given.
  void Forget() { this->Data = nullptr; }
  void ReleaseGraphicsResources(vtkWindow* w);

private:
  vtkSmartPointer<vtkOpenGLBufferObject> Buffer;
  vtkSmartPointer<vtkTextureObject> Texture;
  const std::vector<float>* Data = nullptr; // what the texture holds, its stamp
  unsigned long long Stamp = 0;
  size_t Size = 0; // values the buffer's storage holds (0: none yet)
  bool Active = false;
};

#endif
