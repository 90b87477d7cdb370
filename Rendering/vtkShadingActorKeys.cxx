// SPDX-License-Identifier: BSD-3-Clause
#include "vtkShadingActorKeys.h"

#include "vtkInformationDoubleKey.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkShadingActorKeys);
vtkInformationKeyMacro(vtkShadingActorKeys, SPECULAR_POWER, Double);

//------------------------------------------------------------------------------
void vtkShadingActorKeys::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
