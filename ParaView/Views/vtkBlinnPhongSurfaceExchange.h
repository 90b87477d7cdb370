// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBlinnPhongSurfaceExchange
 * @brief   Gives every rank of a distributed render the visible surfaces of all the others, as
 *          the occluders of its vtkBlinnPhongPass, so that shadows and ambient occlusion cross
 *          pieces exactly.
 *
 * Collective: every rank of the controller calls Exchange() in the same render. Each rank first
 * tells the others whether its traced surfaces changed (one all-reduce of a flag); only then are
 * the surfaces (vtkShadingSurfaces::Collect: points in world coordinates as doubles, polygon and
 * strip connectivity as vtkIdType) all-gathered. Memory per rank: the other ranks' traced surfaces,
 * 24 bytes a point and 8 (n + 1) bytes a polygon of n points (32 bytes a triangle), kept as a
 * vtkPolyData plus the ray service's float copy.
 *
 * Private to the plugin's view module (not installed).
 */
#ifndef vtkBlinnPhongSurfaceExchange_h
#define vtkBlinnPhongSurfaceExchange_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <functional>

class vtkMultiProcessController;
class vtkPolyData;
class vtkRenderer;

class vtkBlinnPhongSurfaceExchange
{
public:
  vtkBlinnPhongSurfaceExchange();
  ~vtkBlinnPhongSurfaceExchange();

  /**
   * The other ranks' traced surfaces, up to date for `renderer`'s (collective over
   * `controller`). Returns the occluders (empty with one rank). The same object is returned
   * while no rank's surfaces changed.
   */
  vtkPolyData* Exchange(vtkMultiProcessController* controller, vtkRenderer* renderer);

  /**
   * The same for any surfaces (collective): `collect` writes this rank's (polygons and strips
   * are sent), called only when some rank's `signature` differs from its last one.
   */
  vtkPolyData* Exchange(vtkMultiProcessController* controller, vtkMTimeType signature,
    const std::function<void(vtkPolyData*)>& collect);

  /// Forget the occluders (a render that is not distributed).
  void Clear();

  ///@{
  /// Bytes this rank sent and received in the last exchange that moved surfaces, and how many.
  vtkIdType GetBytesSent() const { return this->BytesSent; }
  vtkIdType GetBytesReceived() const { return this->BytesReceived; }
  int GetNumberOfExchanges() const { return this->Exchanges; }
  ///@}

private:
  vtkSmartPointer<vtkPolyData> Occluders;
  vtkMTimeType LastSignature = 0;
  bool HaveSignature = false;
  vtkIdType BytesSent = 0;
  vtkIdType BytesReceived = 0;
  int Exchanges = 0;
};

#endif
