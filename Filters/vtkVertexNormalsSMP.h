// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkVertexNormalsSMP.h
 * @brief  vtkSMPTools::For, or a plain call on the calling thread for small ranges (private).
 *
 * Starting parallel work costs tens of microseconds (more on a loaded machine), which dominates
 * vtkVertexNormals on small meshes. Each stage passes the range below which it runs serially.
 * The functor must have Initialize() (called once here, as vtkSMPTools calls it once per thread)
 * and operator()(first, last); its results must not depend on the partition (they do not: every
 * stage accumulates per point or per block in cell order).
 */
#ifndef vtkVertexNormalsSMP_h
#define vtkVertexNormalsSMP_h

#include "vtkSMPTools.h"
#include "vtkType.h"

namespace vtkVertexNormalsPrivate
{
template <typename Functor>
void ForRange(vtkIdType first, vtkIdType last, vtkIdType grain, vtkIdType serialLimit, Functor& f)
{
  if (last - first > serialLimit)
  {
    vtkSMPTools::For(first, last, grain, f);
  }
  else if (last > first)
  {
    f.Initialize();
    f(first, last);
  }
}
} // namespace vtkVertexNormalsPrivate

#endif
