// SPDX-License-Identifier: BSD-3-Clause
// Fuzz harness 1 (issue 16): bytes -> a vtkPolyData -> vtkVertexNormals in the weighting the
// bytes choose (every weighting is reached across inputs), with or without cell normals, then up
// to two in-place edits of the connectivity or the points, each followed by a re-execution of the
// kept filter and a fresh one. The filters are kept across inputs (one per weighting).
//
// The bytes choose: float or double points (hard values: NaN, +-Inf, 1e30, 1e18, denormals, 0,
// -0, raw bits, small grid values), 32- or 64-bit cell storage, the four cell arrays (verts,
// lines, polys, strips) with ids in range, one past the end, negative or huge, duplicates, and
// sometimes raw offsets that do not match the connectivity; then edits made in place (an id, a
// point), followed by Modified() on the edited array and the poly data.
//
// The module's promises are checked, and a broken one aborts (so it counts as a crash):
// - an output that has points has one finite unit normal per point (never NaN or Inf);
// - every id the output carries is in range, and its offsets are consistent;
// - the input is bad (non-finite point, id out of range, inconsistent offsets) exactly when the
//   output is empty, and an empty output comes with an error;
// - a filter re-executed after an in-place edit gives the bits a fresh filter gives (no stale
//   cached topology).
#include "vtkVertexNormals.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace
{
#define NORMALS_FUZZ_CHECK(condition, what)                                                        \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::fprintf(stderr, "broken promise: %s (%s)\n", what, #condition);                         \
      std::abort();                                                                                \
    }                                                                                              \
  } while (0)

// Reads the input bytes; once they run out every read returns 0.
class Bytes
{
public:
  Bytes(const uint8_t* data, size_t size)
    : Data(data)
    , Size(size)
  {
  }
  uint8_t Byte() { return this->Pos < this->Size ? this->Data[this->Pos++] : 0; }
  uint32_t U32()
  {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
    {
      v = (v << 8) | this->Byte();
    }
    return v;
  }
  // A coordinate: mostly small grid values, often a hard value.
  double Coordinate()
  {
    const uint8_t kind = this->Byte();
    switch (kind % 16)
    {
      case 0:
        return std::numeric_limits<double>::quiet_NaN();
      case 1:
        return (kind & 16) ? std::numeric_limits<double>::infinity()
                           : -std::numeric_limits<double>::infinity();
      case 2:
        return (kind & 16) ? 1e30 : -1e30;
      case 3:
        return (kind & 16) ? 1e18 : 1e-18;
      case 4:
        return (kind & 16) ? std::numeric_limits<float>::denorm_min()
                           : std::numeric_limits<double>::denorm_min();
      case 5:
        return (kind & 16) ? 0.0 : -0.0;
      case 6:
      {
        const uint32_t bits = this->U32();
        float f;
        std::memcpy(&f, &bits, sizeof(f));
        return f;
      }
      default:
        return (static_cast<int>(this->Byte()) - 128) / 16.0;
    }
  }
  // A point id: mostly in range, sometimes one past the end, negative or huge.
  vtkIdType Id(vtkIdType numPts)
  {
    const uint8_t b = this->Byte();
    if (b < 0xF0)
    {
      return numPts > 0 ? b % (numPts + (b & 1 ? 0 : 1)) : 0;
    }
    const vtkIdType special[] = { -1, numPts, numPts + 1, -numPts - 1,
      std::numeric_limits<vtkTypeInt32>::max(), std::numeric_limits<vtkTypeInt32>::min(),
      std::numeric_limits<vtkIdType>::max(), std::numeric_limits<vtkIdType>::min() };
    return special[b % 8];
  }
  bool Done() const { return this->Pos >= this->Size; }

private:
  const uint8_t* Data;
  size_t Size;
  size_t Pos = 0;
};

// A cell array of up to 15 cells of up to 7 ids; one in 16 gets raw offsets.
template <typename ArrayT>
vtkSmartPointer<vtkCellArray> MakeCells(Bytes& in, vtkIdType numPts)
{
  using ValueT = typename ArrayT::ValueType;
  vtkNew<ArrayT> offsets, conn;
  const int numCells = in.Byte() % 16;
  const bool raw = in.Byte() % 16 == 0;
  offsets->InsertNextValue(0);
  for (int c = 0; c < numCells; ++c)
  {
    const int n = in.Byte() % 8;
    for (int i = 0; i < n; ++i)
    {
      conn->InsertNextValue(static_cast<ValueT>(in.Id(numPts)));
    }
    offsets->InsertNextValue(static_cast<ValueT>(conn->GetNumberOfValues()));
  }
  if (raw)
  {
    for (vtkIdType k = 0; k < offsets->GetNumberOfValues(); ++k)
    {
      offsets->SetValue(k, static_cast<ValueT>(static_cast<int>(in.Byte()) - 4));
    }
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, conn);
  return cells;
}

vtkSmartPointer<vtkCellArray> MakeCells(Bytes& in, vtkIdType numPts, bool ids64)
{
  return ids64 ? MakeCells<vtkTypeInt64Array>(in, numPts)
               : MakeCells<vtkTypeInt32Array>(in, numPts);
}

vtkSmartPointer<vtkPolyData> MakeMesh(Bytes& in)
{
  const uint8_t flags = in.Byte();
  const vtkIdType numPts = in.Byte() % 40;
  vtkNew<vtkPoints> pts;
  pts->SetDataType((flags & 1) ? VTK_DOUBLE : VTK_FLOAT);
  pts->SetNumberOfPoints(numPts);
  for (vtkIdType i = 0; i < numPts; ++i)
  {
    const double x = in.Coordinate(), y = in.Coordinate(), z = in.Coordinate();
    pts->SetPoint(i, x, y, z);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(pts);
  const bool ids64 = (flags & 2) != 0;
  mesh->SetVerts(MakeCells(in, numPts, ids64));
  mesh->SetLines(MakeCells(in, numPts, ids64));
  mesh->SetPolys(MakeCells(in, numPts, ids64));
  mesh->SetStrips(MakeCells(in, numPts, ids64));
  return mesh;
}

// Offsets start at 0, never decrease, end at the connectivity size; ids in [0, numPts).
bool CellsValid(vtkCellArray* ca, vtkIdType numPts)
{
  if (!ca)
  {
    return true;
  }
  vtkDataArray* off = ca->GetOffsetsArray();
  vtkDataArray* conn = ca->GetConnectivityArray();
  const vtkIdType no = off->GetNumberOfValues(), nc = conn->GetNumberOfValues();
  if (no < 1 || off->GetComponent(0, 0) != 0 || off->GetComponent(no - 1, 0) != nc)
  {
    return false;
  }
  for (vtkIdType k = 1; k < no; ++k)
  {
    if (off->GetComponent(k, 0) < off->GetComponent(k - 1, 0))
    {
      return false;
    }
  }
  for (vtkIdType e = 0; e < nc; ++e)
  {
    const double id = conn->GetComponent(e, 0);
    if (id < 0 || id >= numPts)
    {
      return false;
    }
  }
  return true;
}

// What the filter must accept: finite points, valid cells, some faces.
bool InputIsGood(vtkPolyData* mesh)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return false;
    }
  }
  vtkCellArray* arrays[] = { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(),
    mesh->GetStrips() };
  for (vtkCellArray* ca : arrays)
  {
    if (!CellsValid(ca, n))
    {
      return false;
    }
  }
  return n > 0 && mesh->GetPolys()->GetNumberOfCells() + mesh->GetStrips()->GetNumberOfCells() > 0;
}

// Counts the filter's errors or swallows its warnings (an observed event is not printed; the
// global display must stay on, or vtkErrorMacro sends no event at all).
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

// Runs the filter and checks every promise on its output. Returns the output normals (or null).
vtkSmartPointer<vtkDataArray> RunAndCheck(vtkVertexNormals* f, vtkPolyData* mesh)
{
  vtkNew<ErrorCounter> errors, warnings;
  const unsigned long errorTag = f->AddObserver(vtkCommand::ErrorEvent, errors);
  const unsigned long warningTag = f->AddObserver(vtkCommand::WarningEvent, warnings);
  const int before = errors->Count;
  f->Modified();
  f->Update();
  f->RemoveObserver(errorTag);
  f->RemoveObserver(warningTag);
  vtkPolyData* out = f->GetOutput();
  const bool good = InputIsGood(mesh);
  const vtkIdType n = out->GetNumberOfPoints();
  NORMALS_FUZZ_CHECK((n > 0) == good, "output non-empty exactly when the input is good");
  if (n == 0)
  {
    NORMALS_FUZZ_CHECK(errors->Count > before, "an empty output comes with an error");
    NORMALS_FUZZ_CHECK(out->GetNumberOfCells() == 0, "an empty output has no cells");
    return nullptr;
  }
  NORMALS_FUZZ_CHECK(n == mesh->GetNumberOfPoints(), "the output keeps the input points");
  vtkCellArray* arrays[] = { out->GetVerts(), out->GetLines(), out->GetPolys(), out->GetStrips() };
  for (vtkCellArray* ca : arrays)
  {
    NORMALS_FUZZ_CHECK(CellsValid(ca, n), "output ids in range, offsets consistent");
  }
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  NORMALS_FUZZ_CHECK(normals && normals->GetNumberOfTuples() == n, "one normal per point");
  NORMALS_FUZZ_CHECK(normals->GetNumberOfComponents() == 3, "3-component normals");
  for (vtkIdType i = 0; i < n; ++i)
  {
    double v[3];
    normals->GetTuple(i, v);
    NORMALS_FUZZ_CHECK(
      std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]), "no NaN or Inf normal");
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    NORMALS_FUZZ_CHECK(std::fabs(len - 1.0) < 1e-5, "unit normals");
  }
  vtkDataArray* cellNormals = out->GetCellData()->GetNormals();
  if (f->GetComputeCellNormals())
  {
    NORMALS_FUZZ_CHECK(cellNormals && cellNormals->GetNumberOfTuples() == out->GetNumberOfCells(),
      "one cell normal per cell");
    for (vtkIdType i = 0; i < cellNormals->GetNumberOfValues(); ++i)
    {
      NORMALS_FUZZ_CHECK(
        std::isfinite(cellNormals->GetComponent(i / 3, i % 3)), "no NaN or Inf cell normal");
    }
  }
  auto copy = vtkSmartPointer<vtkDataArray>::Take(normals->NewInstance());
  copy->DeepCopy(normals);
  return copy;
}

bool SameBits(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b)
  {
    return a == b;
  }
  const vtkIdType n = a->GetNumberOfValues();
  if (n != b->GetNumberOfValues())
  {
    return false;
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const float x = static_cast<float>(a->GetComponent(i / 3, i % 3));
    const float y = static_cast<float>(b->GetComponent(i / 3, i % 3));
    if (std::memcmp(&x, &y, sizeof(float)) != 0)
    {
      return false;
    }
  }
  return true;
}

// One in-place edit chosen by the bytes, then Modified() on what was edited and on the mesh.
void EditInPlace(Bytes& in, vtkPolyData* mesh)
{
  const uint8_t what = in.Byte();
  const vtkIdType numPts = mesh->GetNumberOfPoints();
  if (what % 3 == 2 && numPts > 0)
  {
    vtkPoints* pts = mesh->GetPoints();
    const double x = in.Coordinate(), y = in.Coordinate(), z = in.Coordinate();
    pts->SetPoint(in.Byte() % numPts, x, y, z);
    pts->Modified();
  }
  else
  {
    vtkCellArray* ca =
      what % 3 == 0 ? mesh->GetPolys() : (what & 8 ? mesh->GetLines() : mesh->GetStrips());
    vtkDataArray* conn = ca->GetConnectivityArray();
    const vtkIdType nc = conn->GetNumberOfValues();
    const vtkIdType at = nc > 0 ? in.Byte() % nc : 0;
    const vtkIdType id = in.Id(numPts);
    if (auto* c64 = vtkTypeInt64Array::SafeDownCast(conn))
    {
      if (nc > 0)
      {
        c64->SetValue(at, id);
      }
    }
    else if (auto* c32 = vtkTypeInt32Array::SafeDownCast(conn))
    {
      if (nc > 0)
      {
        c32->SetValue(at, static_cast<vtkTypeInt32>(id)); // wraps like any 32-bit store
      }
    }
    conn->Modified(); // VTK 9.1: the vtkCellArray's own MTime does not change
  }
  if (what & 16)
  {
    mesh->Modified();
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  // One filter per weighting, kept across inputs: each input also tests that a cache computed
  // for another mesh (maybe at the same address) is never taken for this one.
  static vtkSmartPointer<vtkVertexNormals> filters[4];
  Bytes in(data, size);
  vtkSmartPointer<vtkPolyData> mesh = MakeMesh(in);
  const uint8_t options = in.Byte();
  const int w = options % 4;
  if (!filters[w])
  {
    filters[w] = vtkSmartPointer<vtkVertexNormals>::New();
    filters[w]->SetWeighting(w);
  }
  vtkVertexNormals* f = filters[w];
  f->SetComputeCellNormals((options >> 2) & 1);
  f->SetInputData(mesh);
  RunAndCheck(f, mesh);
  // One or two edits in place; the kept filter must agree bit for bit with a fresh one.
  const int rounds = (options & 8) ? 2 : 1;
  for (int round = 0; round < rounds && !in.Done(); ++round)
  {
    EditInPlace(in, mesh);
    vtkSmartPointer<vtkDataArray> cached = RunAndCheck(f, mesh);
    vtkNew<vtkVertexNormals> fresh;
    fresh->SetWeighting(w);
    fresh->SetComputeCellNormals(f->GetComputeCellNormals());
    fresh->SetInputData(mesh);
    vtkSmartPointer<vtkDataArray> expected = RunAndCheck(fresh, mesh);
    NORMALS_FUZZ_CHECK(SameBits(cached, expected), "re-execution after an edit == fresh filter");
  }
  return 0;
}
