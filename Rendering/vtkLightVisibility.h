// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLightVisibility
 * @brief   Light as data: shadows, 1/r^2 irradiance and ambient occlusion of a mesh as arrays,
 *          traced with Embree (no rendering, no display).
 *
 * Input port 0: the receivers (vtkPolyData with polygons or strips). Optional input port 1: the
 * occluders (vtkPolyData). Without port 1 the receivers occlude themselves; with it, receivers and
 * occluders both occlude.
 *
 * Lights (AddLight / RemoveAllLights) are in world coordinates, one output component each in the
 * order they were added:
 * - positional lights (vtkLight::SetPositional(true)) fall off as Intensity / r^2; a positional
 *   light with a cone angle below 90 degrees is a spot, with VTK's cone angle and exponent, exactly
 *   as vtkBlinnPhongPass treats it (vtkLight's default cone angle is 30: a spot);
 * - directional lights (positional off) shine along FocalPoint - Position, with no falloff;
 * - light colours and VTK's attenuation values are ignored (intensity only); a switched-off light
 *   gets a zero component and casts no rays.
 *
 * Where: SetAssociationToPoints() (the default) evaluates at the points with the input's active
 * point normals, or area-weighted vertex normals (vtkVertexNormals) when it has none;
 * SetAssociationToCells() at each cell's centroid with its face normal (Newell's for polygons).
 * Normals are one-sided: a point facing away from a light gets nothing from it.
 *
 * Output: the receivers (same points and cells, shallow-copied) with float arrays in the point
 * data (or cell data):
 * - "LightVisibility", one component per light: 1 unoccluded, 0 occluded; 0 too wherever the light
 *   cannot reach the front side of the point (facing away, outside the cone, a non-finite point or
 *   normal);
 * - "Irradiance": sum over lights of Intensity max(0, n.l) visibility / r^2 (no 1/r^2 for
 *   directional lights); r^2 is clamped below at MinimumDistance^2 as in the pass;
 * - "AmbientOcclusion" (only with AmbientOcclusionSamples > 0): the unoccluded fraction of
 *   cosine-weighted hemisphere rays of length AmbientOcclusionDistance.
 *
 * The rays are those of vtkBlinnPhongPass's shadows (the same ray service): origins offset by a
 * bound on the point's floating-point error, no fixed epsilon; AO directions from a rotated
 * Hammersley set keyed by the point or cell id, so the output is bitwise identical run to run and
 * for any number of threads.
 *
 * Bad input: no lights and AO off give one error and the output without the new arrays; NaN or
 * Inf points get 0 in every array (counted in GetNumberOfInvalidPointsLastExecute()); an empty
 * input gives an empty output.
 */
#ifndef vtkLightVisibility_h
#define vtkLightVisibility_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkShadingRenderingModule.h" // for export macro

#include "vtkSmartPointer.h" // for AdditionalOccluders

#include <memory> // for std::unique_ptr

class vtkLight;
class vtkPolyData;
class vtkLightCollection;

class VTKSHADINGRENDERING_EXPORT vtkLightVisibility : public vtkPolyDataAlgorithm
{
public:
  static vtkLightVisibility* New();
  vtkTypeMacro(vtkLightVisibility, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum AssociationType
  {
    POINTS = 0,
    CELLS = 1
  };

  ///@{
  /// The lights, in world coordinates; one output component each, in the order added.
  void AddLight(vtkLight* light);
  void RemoveAllLights();
  vtkLightCollection* GetLights();
  ///@}

  ///@{
  /// Evaluate at the points (default) or at the cell centroids.
  vtkSetClampMacro(Association, int, POINTS, CELLS);
  vtkGetMacro(Association, int);
  void SetAssociationToPoints() { this->SetAssociation(POINTS); }
  void SetAssociationToCells() { this->SetAssociation(CELLS); }
  ///@}

  ///@{
  /**
   * Ambient occlusion: cosine-weighted hemisphere rays per point (0 = off, the default) and their
   * length (<= 0: a tenth of the bounding diagonal of receivers and occluders together, the
   * default). A negative count or a non-finite distance is rejected with an error.
   */
  void SetAmbientOcclusionSamples(int n);
  vtkGetMacro(AmbientOcclusionSamples, int);
  void SetAmbientOcclusionDistance(double d);
  vtkGetMacro(AmbientOcclusionDistance, double);
  ///@}

  ///@{
  /// r^2 is clamped below at MinimumDistance^2 (a light on the surface stays finite). Default
  /// 1e-6; it must be positive and finite.
  void SetMinimumDistance(double d);
  vtkGetMacro(MinimumDistance, double);
  ///@}

  ///@{
  /// Counters of the last execution.
  vtkGetMacro(NumberOfRaysLastExecute, vtkIdType);
  vtkGetMacro(NumberOfInvalidPointsLastExecute, vtkIdType);
  ///@}

  /**
   * Embree scene builds since this filter was created. The scene (and the shading points) is
   * kept while the receivers, the occluders (their MTimes) and the association are unchanged: a
   * change of lights or AO settings alone re-traces without rebuilding it.
   */
  vtkGetMacro(NumberOfBVHBuilds, vtkIdType);

  /// The MTime includes the lights'.
  vtkMTimeType GetMTime() override;

  /// Port 1 (optional) is the occluders: SetOccluderConnection / SetOccluderData.
  void SetOccluderConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetOccluderData(vtkDataObject* data) { this->SetInputData(1, data); }

protected:
  vtkLightVisibility();
  ~vtkLightVisibility() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Surfaces that occlude besides port 1's, set by a subclass before RequestData (e.g. the
   * other MPI ranks' pieces, ParaView's vtkPVLightVisibility); kept in the scene while the same
   * object with the same MTime is given. Not part of the filter's MTime.
   */
  vtkSmartPointer<vtkPolyData> AdditionalOccluders;

  int Association = POINTS;
  int AmbientOcclusionSamples = 0;
  double AmbientOcclusionDistance = 0.0;
  double MinimumDistance = 1e-6;
  vtkIdType NumberOfRaysLastExecute = 0;
  vtkIdType NumberOfInvalidPointsLastExecute = 0;
  vtkIdType NumberOfBVHBuilds = 0;

private:
  vtkLightVisibility(const vtkLightVisibility&) = delete;
  void operator=(const vtkLightVisibility&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
