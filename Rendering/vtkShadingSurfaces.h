// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingSurfaces.h
 * @brief  The surfaces vtkBlinnPhongPass ray-traces for a renderer, as one world-coordinate
 *         vtkPolyData: what a distributed renderer sends the other ranks as their occluders
 *         (vtkBlinnPhongPass::SetOccluders).
 */
#ifndef vtkShadingSurfaces_h
#define vtkShadingSurfaces_h

#include "vtkShadingRenderingModule.h" // for export macro
#include "vtkType.h"                   // for vtkMTimeType

class vtkPolyData;
class vtkRenderer;

namespace vtkShadingSurfaces
{
/**
 * Replaces `out` by the visible, lit, surface-represented meshes of `renderer` (poly data and the
 * poly-data blocks of composite data sets, as the pass traces them): points through each actor's
 * matrix in double precision, polygons and triangle strips kept (ids shifted); no point or cell
 * data. Returns the number of meshes.
 */
VTKSHADINGRENDERING_EXPORT int Collect(vtkRenderer* renderer, vtkPolyData* out);

/**
 * A value that changes whenever what Collect() returns may change (the traced meshes, their
 * data's MTimes and their actors' matrices); Collect() need not be called while it is the same.
 */
VTKSHADINGRENDERING_EXPORT vtkMTimeType Signature(vtkRenderer* renderer);
} // namespace vtkShadingSurfaces

#endif
