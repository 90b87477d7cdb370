// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkShadingActorKeys
 * @brief   Information keys vtkShading reads from an actor's property keys
 *          (vtkActor::GetPropertyKeys()).
 *
 * SPECULAR_POWER(): the Blinn-Phong exponent p of the actor (a double >= 0), which lifts
 * vtkProperty's [0, 128] limit on SpecularPower (the seed's typical p is 100-200).
 * vtkBlinnPhongPass::SPECULAR_POWER() is this key, and vtkBlinnPhongPass::SetActorSpecularPower()
 * sets it with a check. The scene reader, the pass and the CPU reference all read it here, so
 * none of them needs the pass's header for it.
 */
#ifndef vtkShadingActorKeys_h
#define vtkShadingActorKeys_h

#include "vtkObject.h"
#include "vtkShadingRenderingModule.h" // for export macro

class vtkInformationDoubleKey;

class VTKSHADINGRENDERING_EXPORT vtkShadingActorKeys : public vtkObject
{
public:
  static vtkShadingActorKeys* New();
  vtkTypeMacro(vtkShadingActorKeys, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The Blinn-Phong specular exponent of an actor (see the class description).
  static vtkInformationDoubleKey* SPECULAR_POWER();

protected:
  vtkShadingActorKeys() = default;
  ~vtkShadingActorKeys() override = default;

private:
  vtkShadingActorKeys(const vtkShadingActorKeys&) = delete;
  void operator=(const vtkShadingActorKeys&) = delete;
};

#endif
