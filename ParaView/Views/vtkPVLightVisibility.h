// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVLightVisibility
 * @brief   vtkLightVisibility for ParaView (the LightVisibility proxy of the vtkShading plugin):
 *          lights as properties, and occluders across MPI ranks.
 *
 * - Lights as data the server manager can set: point lights (AddPointLight: a position and an
 *   intensity, 1/r^2 falloff, no cone) and directional lights (AddDirectionalLight: the
 *   direction toward the light and an intensity), each list cleared by its own RemoveAll call
 *   (the proxy's repeated PointLights and DirectionalLights properties). Lights added with
 *   vtkLightVisibility::AddLight stay as they are.
 * - Under MPI each rank holds a piece: before each execution every rank receives the other
 *   ranks' receivers and occluders (their polygons and strips, ghost cells left out) through
 *   vtkBlinnPhongSurfaceExchange as additional occluders, so a piece held by another rank still
 *   casts its shadow and occludes ambient occlusion. The exchange moves surfaces only when some
 *   rank's inputs changed (one all-reduce otherwise); the received surfaces stay in the ray
 *   scene while they are the same. Memory per rank: the other ranks' surfaces, 24 bytes a point
 *   and 32 a triangle, plus the ray service's float copy. ExchangeOccluders off traces each
 *   piece alone (for comparison).
 *
 * Collective under MPI: every rank of the controller executes the filter together, as ParaView's
 * pipelines do.
 */
#ifndef vtkPVLightVisibility_h
#define vtkPVLightVisibility_h

#include "vtkLightVisibility.h"
#include "vtkShadingParaViewViewsModule.h" // for export macro

#include <memory> // for std::unique_ptr

class vtkMultiProcessController;

class VTKSHADINGPARAVIEWVIEWS_EXPORT vtkPVLightVisibility : public vtkLightVisibility
{
public:
  static vtkPVLightVisibility* New();
  vtkTypeMacro(vtkPVLightVisibility, vtkLightVisibility);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// A point light at (x, y, z) of `intensity` (falls off as intensity / r^2; not a spot).
  /// Non-finite values are rejected with an error.
  void AddPointLight(double x, double y, double z, double intensity);
  void RemoveAllPointLights();
  ///@}

  ///@{
  /// A directional light from the direction (x, y, z) (toward the light) of `intensity`. A zero
  /// or non-finite direction or a non-finite intensity is rejected with an error.
  void AddDirectionalLight(double x, double y, double z, double intensity);
  void RemoveAllDirectionalLights();
  ///@}

  ///@{
  /// Under MPI, the other ranks' pieces occlude this rank's points (default on).
  vtkSetMacro(ExchangeOccluders, bool);
  vtkGetMacro(ExchangeOccluders, bool);
  vtkBooleanMacro(ExchangeOccluders, bool);
  ///@}

  ///@{
  /// The controller of the ranks (default: the global one).
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /// Bytes this rank sent and received in the last exchange that moved surfaces, and how many
  /// exchanges moved them.
  vtkIdType GetExchangeBytesSent();
  vtkIdType GetExchangeBytesReceived();
  int GetNumberOfExchanges();
  ///@}

protected:
  vtkPVLightVisibility();
  ~vtkPVLightVisibility() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool ExchangeOccluders = true;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkPVLightVisibility(const vtkPVLightVisibility&) = delete;
  void operator=(const vtkPVLightVisibility&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
