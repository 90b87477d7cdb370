// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVertexNormals
 * @brief   Vertex normals from face normals with a choice of weighting.
 *
 * vtkVertexNormals computes one unit normal per point of a polygonal mesh as the normalised,
 * weighted sum of the normals of the faces around it:
 *
 * - Uniform: unit face normals averaged, N_v = sum N_i / |sum N_i|;
 * - Area (default): weight proportional to the face area;
 * - Angle: weight equal to the face's angle at the vertex (Thuermer & Wuethrich);
 * - Max: Max's 1999 weights, (a x b)/(|a|^2 |b|^2) per corner, exact on spheres.
 *
 * The output is the input geometry, with its point and cell data passed through, plus a float
 * point array "Normals" set as the active normals. With ComputeCellNormals on, the unit face
 * normals are added as active cell normals as well (vertex and line cells get (0,0,0)).
 *
 * Triangles, polygons (Newell's normal) and triangle strips contribute. Vertex and line cells are
 * passed through and ignored for normals, with one warning per filter; their ids are checked like
 * those of the faces, so the output never carries an id outside [0, number of points). Points
 * may be float or double; differences are taken in the input's precision so huge offsets stay
 * exact.
 *
 * A point that has no usable normal (unreferenced, touched only by degenerate faces, or whose
 * contributions cancel) gets FallbackNormal, (0,0,1) by default, and is counted in
 * GetNumberOfFallbackNormals(). No output component is ever NaN or Inf.
 *
 * The filter runs in parallel with vtkSMPTools and its output is bitwise identical for any number
 * of threads: each point owns its sum, which is accumulated in cell order whatever the
 * partitioning. Small meshes (up to 8192 faces) run on the calling thread.
 * Topology analysis is cached while the cells are unchanged, so animated points re-run faster:
 * the cache is keyed on the four cell arrays, their offsets and connectivity arrays (objects and
 * MTimes: VTK 9.1 does not bump a vtkCellArray's MTime when those are edited in place), the poly
 * data's own MTime and the number of points. Editing ids in place therefore needs Modified() on
 * the edited array (or the cell array, or the poly data), as VTK requires anyway.
 *
 * Distributed (several pieces): the filter asks its input for one ghost level more than it is
 * asked for, so that where the pipeline provides ghost cells (e.g. vtkGhostCellsGenerator) every
 * owned point sees all of its faces and gets the serial normal; the ghost arrays (vtkGhostType)
 * are passed to the output, so the ghost points and cells stay marked. Without ghost cells the
 * points on a piece's boundary see only that piece's faces.
 *
 * Bad input (NaN or Inf points, out-of-range or negative point ids in any cell array, including
 * vertex and line cells, cell arrays whose offsets do not start at 0, decrease or do not end at
 * the connectivity size, no points or no faces) reports a vtkErrorMacro and produces an empty
 * output.
 *
 * The arithmetic lives in the VTK-free header vtkShadingNormalsCore.h.
 */
#ifndef vtkVertexNormals_h
#define vtkVertexNormals_h

#include "vtkPolyDataAlgorithm.h"
#include "vtkShadingFiltersModule.h" // for export macro

#include <memory> // for std::unique_ptr

class VTKSHADINGFILTERS_EXPORT vtkVertexNormals : public vtkPolyDataAlgorithm
{
public:
  static vtkVertexNormals* New();
  vtkTypeMacro(vtkVertexNormals, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum WeightingType
  {
    UNIFORM = 0,
    AREA = 1,
    ANGLE = 2,
    MAX = 3
  };

  ///@{
  /**
   * How face normals are weighted at a vertex. Default AREA.
   */
  vtkSetClampMacro(Weighting, int, UNIFORM, MAX);
  vtkGetMacro(Weighting, int);
  void SetWeightingToUniform() { this->SetWeighting(UNIFORM); }
  void SetWeightingToArea() { this->SetWeighting(AREA); }
  void SetWeightingToAngle() { this->SetWeighting(ANGLE); }
  void SetWeightingToMax() { this->SetWeighting(MAX); }
  const char* GetWeightingAsString();
  static const char* GetWeightingAsString(int weighting);
  ///@}

  ///@{
  /**
   * Also output the unit face normals as active cell normals. Default off.
   */
  vtkSetMacro(ComputeCellNormals, bool);
  vtkGetMacro(ComputeCellNormals, bool);
  vtkBooleanMacro(ComputeCellNormals, bool);
  ///@}

  ///@{
  /**
   * The normal given to a point (or degenerate cell) with no usable normal. It is normalised when
   * set; a zero or non-finite vector is rejected with an error. Default (0,0,1).
   */
  void SetFallbackNormal(double x, double y, double z);
  void SetFallbackNormal(const double n[3]) { this->SetFallbackNormal(n[0], n[1], n[2]); }
  vtkGetVector3Macro(FallbackNormal, double);
  ///@}

  ///@{
  /**
   * Statistics of the last execution.
   */
  vtkGetMacro(NumberOfFallbackNormals, vtkIdType);
  vtkGetMacro(NumberOfDegenerateCells, vtkIdType);
  /// Number of times the topology analysis ran (it is cached while the cells are unchanged).
  vtkGetMacro(NumberOfTopologyBuilds, vtkIdType);
  ///@}

  /**
   * The instruction set of the kernels that float points take in this process: "AVX" (eight
   * triangles or sums per step) where the CPU has it, otherwise "SSE2", or "scalar" in a build
   * without SIMD. Double points take the scalar kernels. Every set gives the same bits. The
   * environment variable VTKSHADING_NORMALS_SIMD=sse2 keeps to SSE2.
   */
  static const char* GetKernelInstructionSet();

protected:
  vtkVertexNormals();
  ~vtkVertexNormals() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// In a piece of several: one ghost level more than asked for downstream, so that the owned
  /// (and the asked-for ghost) points have every face around them.
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Weighting = AREA;
  bool ComputeCellNormals = false;
  double FallbackNormal[3] = { 0.0, 0.0, 1.0 };
  vtkIdType NumberOfFallbackNormals = 0;
  vtkIdType NumberOfDegenerateCells = 0;
  vtkIdType NumberOfTopologyBuilds = 0;
  bool WarnedAboutVertsAndLines = false;

private:
  vtkVertexNormals(const vtkVertexNormals&) = delete;
  void operator=(const vtkVertexNormals&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
