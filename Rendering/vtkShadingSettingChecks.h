// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingSettingChecks.h
 * @brief  The checks of the settings vtkBlinnPhongPass, vtkShadingReferenceRenderer and
 *         vtkLightVisibility share (sample counts, ray lengths, distances): a rejected value is
 *         reported with the owner's vtkErrorMacro and leaves the setting as it was.
 *
 * Private to the module (not installed).
 */
#ifndef vtkShadingSettingChecks_h
#define vtkShadingSettingChecks_h

#include "vtkObject.h"

#include <cmath>

namespace vtkShadingSettings
{

/// A count >= 0 (0 = off).
inline bool ValidCount(vtkObject* owner, const char* name, int n)
{
  if (n < 0)
  {
    vtkErrorWithObjectMacro(owner, << name << " must be >= 0, got " << n << ".");
    return false;
  }
  return true;
}

/// A finite value (of any sign).
inline bool ValidFinite(vtkObject* owner, const char* name, double d)
{
  if (!std::isfinite(d))
  {
    vtkErrorWithObjectMacro(owner, << name << " must be finite, got " << d << ".");
    return false;
  }
  return true;
}

/// A positive, finite value.
inline bool ValidPositive(vtkObject* owner, const char* name, double d)
{
  if (!std::isfinite(d) || !(d > 0.0))
  {
    vtkErrorWithObjectMacro(owner, << name << " must be positive and finite, got " << d << ".");
    return false;
  }
  return true;
}

/// Sets `member` to a valid `value` (the check's result), calling owner->Modified() on a change.
template <typename T>
void Set(vtkObject* owner, bool valid, T& member, T value)
{
  if (valid && value != member)
  {
    member = value;
    owner->Modified();
  }
}

} // namespace vtkShadingSettings

#endif
