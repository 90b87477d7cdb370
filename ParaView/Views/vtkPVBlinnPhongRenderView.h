// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVBlinnPhongRenderView
 * @brief   ParaView's render view drawn through vtkBlinnPhongPass (the BlinnPhongRenderView
 *          proxy of the vtkShading plugin).
 *
 * The pass (its delegate ParaView's vtkPVDefaultPass) goes in through
 * SynchronizedRenderers->SetRenderPass(), the one place ParaView does not overwrite; under MPI
 * IceT composites what each rank's pass drew. Before each distributed render every rank receives
 * the visible surfaces of the others (vtkBlinnPhongSurfaceExchange) as the pass's occluders, so
 * an occluder held by another rank still casts its shadow and occludes ambient occlusion.
 *
 * Shadows has its own setter (SetBlinnPhongShadows, the proxy's Shadows property): RenderView's
 * Shadows acts only with OSPRay and vtkPVRenderView::SetShadows is not virtual.
 */
#ifndef vtkPVBlinnPhongRenderView_h
#define vtkPVBlinnPhongRenderView_h

#include "vtkPVRenderView.h"
#include "vtkShadingParaViewViewsModule.h" // for export macro

#include <memory> // for std::unique_ptr

class vtkBlinnPhongPass;
class vtkBlinnPhongSurfaceExchange;

class VTKSHADINGPARAVIEWVIEWS_EXPORT vtkPVBlinnPhongRenderView : public vtkPVRenderView
{
public:
  static vtkPVBlinnPhongRenderView* New();
  vtkTypeMacro(vtkPVBlinnPhongRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The pass's frequency: 0 Face, 1 Vertex, 2 Fragment (vtkBlinnPhongPass::FrequencyType).
  void SetShadingFrequency(int frequency);
  int GetShadingFrequency();

  ///@{
  /// Embree shadows toward every light (the renderer's UseShadows, as the pass reads it).
  void SetBlinnPhongShadows(int shadows);
  vtkGetMacro(BlinnPhongShadows, int);
  ///@}

  ///@{
  /// Ambient occlusion: rays per shading point (0: off) and their length (0: automatic).
  void SetAmbientOcclusionSamples(int samples);
  int GetAmbientOcclusionSamples();
  void SetAmbientOcclusionDistance(double distance);
  double GetAmbientOcclusionDistance();
  ///@}

  ///@{
  /**
   * Under MPI, give every rank the other ranks' visible surfaces for its shadow and AO rays
   * (default on). Off, each rank traces only its own piece: shadows stop at piece boundaries
   * (for comparison only).
   */
  vtkSetMacro(ExchangeSurfaces, bool);
  vtkGetMacro(ExchangeSurfaces, bool);
  ///@}

  /// The view's pass (its counters: rays, BVH builds).
  vtkBlinnPhongPass* GetBlinnPhongPass();

  ///@{
  /// The last surface exchange of this rank (bytes sent and received) and how many there were.
  vtkIdType GetExchangeBytesSent();
  vtkIdType GetExchangeBytesReceived();
  int GetNumberOfExchanges();
  ///@}

protected:
  vtkPVBlinnPhongRenderView();
  ~vtkPVBlinnPhongRenderView() override;

  /// Every rendering rank, just before it renders: the surface exchange (collective).
  void AboutToRenderOnLocalProcess(bool interactive) override;

  int BlinnPhongShadows = 0;
  bool ExchangeSurfaces = true;

private:
  vtkPVBlinnPhongRenderView(const vtkPVBlinnPhongRenderView&) = delete;
  void operator=(const vtkPVBlinnPhongRenderView&) = delete;

  vtkBlinnPhongPass* Pass;
  std::unique_ptr<vtkBlinnPhongSurfaceExchange> Exchange;
};

#endif
