// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVertexNormals.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVertexNormalsAccumulate.h"
#include "vtkVertexNormalsCellNormals.h"
#include "vtkVertexNormalsPoints.h"
#include "vtkVertexNormalsTopology.h"

#include <algorithm>
#include <cmath>

// The filter runs in stages, each in its own file:
//   1. input validation (here): points and faces are needed, vertex and line cells are ignored;
//   2. points (vtkVertexNormalsPoints): finite check and bounds in one parallel pass;
//   3. topology (vtkVertexNormalsTopology): every cell array checked (offsets and ids), chunks of
//      cells and blocks of points; cached on the cell arrays, their offsets and connectivity
//      arrays, the poly data's own MTime and the number of points;
//   4. accumulation (vtkVertexNormalsAccumulate): per block, face normals and weights summed in
//      cell order, then each sum normalised or replaced by the fallback;
//   5. output assembly (here), with the optional cell normals (vtkVertexNormalsCellNormals).
// The arithmetic that decides a normal is in vtkShadingNormalsCore.h.

vtkStandardNewMacro(vtkVertexNormals);

namespace
{
using namespace vtkVertexNormalsPrivate;

// The cells of a validated input.
struct InputCells
{
  vtkCellArray* Verts = nullptr;
  vtkCellArray* Lines = nullptr;
  vtkCellArray* Polys = nullptr;
  vtkCellArray* Strips = nullptr;
  vtkIdType NumPoints = 0;
  vtkIdType NumVertsLines = 0; // passed through, ignored for normals
};

enum class InputProblem
{
  None,
  NoPoints,
  NoFaces
};

// Stage 1: the input needs points and some polygons or strips.
InputProblem ValidateInput(vtkPolyData* input, InputCells& cells)
{
  cells.NumPoints = input->GetNumberOfPoints();
  if (cells.NumPoints <= 0 || !input->GetPoints())
  {
    return InputProblem::NoPoints;
  }
  cells.Polys = input->GetPolys();
  cells.Strips = input->GetStrips();
  const vtkIdType numPolys = cells.Polys ? cells.Polys->GetNumberOfCells() : 0;
  const vtkIdType numStrips = cells.Strips ? cells.Strips->GetNumberOfCells() : 0;
  if (numPolys + numStrips == 0)
  {
    return InputProblem::NoFaces;
  }
  cells.Verts = input->GetVerts();
  cells.Lines = input->GetLines();
  cells.NumVertsLines = input->GetNumberOfVerts() + input->GetNumberOfLines();
  return InputProblem::None;
}

// The output of a failed execution: empty (the error has been reported).
int EmptyOutput(vtkPolyData* output)
{
  output->Initialize();
  return 1;
}

// Stage 5: the input's geometry and data, plus the point normals (and cell normals if any).
void AssembleOutput(
  vtkPolyData* input, vtkPolyData* output, vtkFloatArray* normals, vtkFloatArray* cellNormals)
{
  output->CopyStructure(input);
  // The input's active normals would be replaced at once: do not copy them in the first place.
  output->GetPointData()->CopyNormalsOff();
  output->GetPointData()->PassData(input->GetPointData());
  if (cellNormals)
  {
    output->GetCellData()->CopyNormalsOff();
  }
  output->GetCellData()->PassData(input->GetCellData());
  output->GetPointData()->SetNormals(normals);
  if (cellNormals)
  {
    output->GetCellData()->SetNormals(cellNormals);
  }
}
} // namespace

struct vtkVertexNormals::Internals
{
  vtkVertexNormalsPrivate::TopologyCache Topology;
  vtkVertexNormalsPrivate::AccumulateScratch Scratch;
};

//------------------------------------------------------------------------------
vtkVertexNormals::vtkVertexNormals()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkVertexNormals::~vtkVertexNormals() = default;

//------------------------------------------------------------------------------
const char* vtkVertexNormals::GetWeightingAsString(int weighting)
{
  switch (weighting)
  {
    case UNIFORM:
      return "Uniform";
    case AREA:
      return "Area";
    case ANGLE:
      return "Angle";
    case MAX:
      return "Max";
    default:
      return "Unknown";
  }
}

//------------------------------------------------------------------------------
const char* vtkVertexNormals::GetWeightingAsString()
{
  return vtkVertexNormals::GetWeightingAsString(this->Weighting);
}

//------------------------------------------------------------------------------
const char* vtkVertexNormals::GetKernelInstructionSet()
{
  return vtkVertexNormalsPrivate::KernelInstructionSet();
}

//------------------------------------------------------------------------------
void vtkVertexNormals::SetFallbackNormal(double x, double y, double z)
{
  const double len = std::sqrt(x * x + y * y + z * z);
  if (!std::isfinite(len) || !(len > 0.0))
  {
    vtkErrorMacro(<< "SetFallbackNormal: (" << x << ", " << y << ", " << z
                  << ") is not a usable direction; keeping (" << this->FallbackNormal[0] << ", "
                  << this->FallbackNormal[1] << ", " << this->FallbackNormal[2] << ").");
    return;
  }
  const double n[3] = { x / len, y / len, z / len };
  if (n[0] != this->FallbackNormal[0] || n[1] != this->FallbackNormal[1] ||
    n[2] != this->FallbackNormal[2])
  {
    std::copy(n, n + 3, this->FallbackNormal);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkVertexNormals::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  const int pieces = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES())
    : 1;
  const int ghosts = outInfo->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  if (pieces > 1)
  {
    inInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), ghosts + 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkVertexNormals::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->NumberOfFallbackNormals = 0;
  this->NumberOfDegenerateCells = 0;
  if (!input || !output)
  {
    vtkErrorMacro(<< "Missing input or output poly data.");
    return 0;
  }
  // The pipeline has already emptied the output (PrepareForNewData); an error empties it again
  // in case the caller reuses it.

  // Stage 1: input validation.
  InputCells cells;
  switch (ValidateInput(input, cells))
  {
    case InputProblem::NoPoints:
      vtkErrorMacro(<< "Input has no points: nothing to compute normals for.");
      return EmptyOutput(output);
    case InputProblem::NoFaces:
      vtkErrorMacro(<< "Input has no polygons or triangle strips: vertex normals need faces.");
      return EmptyOutput(output);
    default:
      break;
  }
  if (cells.NumVertsLines > 0 && !this->WarnedAboutVertsAndLines)
  {
    vtkWarningMacro(<< "Input has " << cells.NumVertsLines
                    << " vertex/line cells; they are passed through and ignored for normals.");
    this->WarnedAboutVertsAndLines = true;
  }

  // Stage 2: the points as float or double, checked finite, and their bounds.
  const PointsView points = MakePointsView(input->GetPoints());
  const PointsScan scan = ScanPoints(points);
  if (scan.NonFinite > 0)
  {
    vtkErrorMacro(<< "Input has non-finite (NaN or Inf) point coordinates; no normals computed.");
    return EmptyOutput(output);
  }
  this->UpdateProgress(0.1);

  // Stage 3: topology analysis and cell validation (cached while the cells are unchanged). The
  // poly data's own MTime (vtkObject's, without its points') is part of the key.
  TopologyCache& topology = this->Internal->Topology;
  const vtkMTimeType dataTime = input->vtkObject::GetMTime();
  switch (topology.Update(
    CellSource{ cells.Verts, cells.Lines, cells.Polys, cells.Strips, cells.NumPoints, dataTime }))
  {
    case TopologyCache::Status::BadIds:
      vtkErrorMacro(<< "Input cells reference point ids outside [0, " << cells.NumPoints
                    << "); no normals computed.");
      return EmptyOutput(output);
    case TopologyCache::Status::BadOffsets:
      vtkErrorMacro(<< "Input cell arrays are inconsistent (offsets that do not start at 0, "
                       "decrease or do not end at the connectivity size); no normals computed.");
      return EmptyOutput(output);
    case TopologyCache::Status::Built:
      ++this->NumberOfTopologyBuilds;
      break;
    default:
      break;
  }
  this->UpdateProgress(0.3);

  // Stage 4: per-block accumulation of the weighted face normals, and normalisation.
  const float fallback[3] = { static_cast<float>(this->FallbackNormal[0]),
    static_cast<float>(this->FallbackNormal[1]), static_cast<float>(this->FallbackNormal[2]) };
  AccumulateInput job;
  job.Points = &points;
  job.Polys = cells.Polys;
  job.Topology = &topology;
  job.Weighting = this->Weighting;
  job.Scale = ContributionScale(scan.Bounds, this->Weighting);
  std::copy(fallback, fallback + 3, job.Fallback);
  job.Progress = this;
  job.Scratch = &this->Internal->Scratch;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(cells.NumPoints);
  const AccumulateCounts counts = AccumulateNormals(job, normals->GetPointer(0));
  this->NumberOfFallbackNormals = counts.Fallbacks;
  this->NumberOfDegenerateCells = counts.Degenerate;

  // Stage 5: output assembly.
  vtkSmartPointer<vtkFloatArray> cellNormals;
  if (this->ComputeCellNormals)
  {
    cellNormals = vtkVertexNormalsPrivate::ComputeCellNormals(input, points, fallback);
  }
  AssembleOutput(input, output, normals, cellNormals);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkVertexNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Weighting: " << this->GetWeightingAsString() << "\n";
  os << indent << "ComputeCellNormals: " << (this->ComputeCellNormals ? "On" : "Off") << "\n";
  os << indent << "FallbackNormal: (" << this->FallbackNormal[0] << ", " << this->FallbackNormal[1]
     << ", " << this->FallbackNormal[2] << ")\n";
  os << indent << "NumberOfFallbackNormals: " << this->NumberOfFallbackNormals << "\n";
  os << indent << "NumberOfDegenerateCells: " << this->NumberOfDegenerateCells << "\n";
  os << indent << "NumberOfTopologyBuilds: " << this->NumberOfTopologyBuilds << "\n";
  os << indent << "KernelInstructionSet: " << vtkVertexNormals::GetKernelInstructionSet() << "\n";
}
