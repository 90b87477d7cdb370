// SPDX-License-Identifier: BSD-3-Clause
// Fuzz harness 5: bytes -> receivers and occluders (vtkShadingFuzzPolyData.h: hard coordinates,
// every cell kind, ids out of range, inconsistent offsets, short normal arrays), lights, AO and
// association settings -> vtkLightVisibility, run again after an in-place edit of the points
// (the cached scene must follow the input's MTime).
//
// The promise checked: no crash or Embree assertion; either an error with an empty output, or
// the output's LightVisibility and AmbientOcclusion values in [0, 1] and Irradiance finite and
// >= 0, one tuple per point (cell); every cell id of the output in range.
#include "vtkShadingFuzzPolyData.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkLight.h"
#include "vtkLightVisibility.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cstdint>

using vtkShadingFuzz::Input;
using vtkShadingFuzz::InRange;

namespace
{

void CheckIds(vtkPolyData* pd)
{
  const vtkIdType n = pd->GetNumberOfPoints();
  for (vtkCellArray* cells : { pd->GetVerts(), pd->GetLines(), pd->GetPolys(), pd->GetStrips() })
  {
    if (!cells || cells->GetNumberOfCells() == 0)
    {
      continue;
    }
    VTKSHADING_FUZZ_CHECK(cells->IsValid(), "output cell arrays consistent");
    vtkIdType npts;
    const vtkIdType* ids;
    for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
    {
      cells->GetCellAtId(c, npts, ids);
      for (vtkIdType k = 0; k < npts; ++k)
      {
        VTKSHADING_FUZZ_CHECK(ids[k] >= 0 && ids[k] < n, "output ids in range");
      }
    }
  }
}

void CheckOutput(vtkLightVisibility* filter, int lights)
{
  vtkPolyData* out = filter->GetOutput();
  CheckIds(out);
  vtkDataSetAttributes* attributes = filter->GetAssociation() == vtkLightVisibility::POINTS
    ? static_cast<vtkDataSetAttributes*>(out->GetPointData())
    : static_cast<vtkDataSetAttributes*>(out->GetCellData());
  const vtkIdType tuples = filter->GetAssociation() == vtkLightVisibility::POINTS
    ? out->GetNumberOfPoints()
    : out->GetNumberOfCells();
  for (const char* name : { "LightVisibility", "AmbientOcclusion", "Irradiance" })
  {
    vtkDataArray* a = attributes->GetArray(name);
    if (!a)
    {
      continue;
    }
    VTKSHADING_FUZZ_CHECK(a->GetNumberOfTuples() == tuples, "one tuple per point or cell");
    const bool unit = name[0] != 'I';
    if (name[0] == 'L')
    {
      VTKSHADING_FUZZ_CHECK(a->GetNumberOfComponents() == std::max(1, lights), "components");
    }
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      const double v = a->GetVariantValue(i).ToDouble();
      VTKSHADING_FUZZ_CHECK(unit ? InRange(v, 0.0, 1.0) : InRange(v, 0.0, 1e308), name);
    }
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = (vtkObject::GlobalWarningDisplayOff(), true); // once per process
  (void)quiet;
  Input in(data, size);
  vtkSmartPointer<vtkPolyData> receivers = vtkShadingFuzz::FuzzPolyData(in);
  vtkSmartPointer<vtkPolyData> occluders =
    in.Bool() ? vtkShadingFuzz::FuzzPolyData(in) : vtkSmartPointer<vtkPolyData>();
  vtkNew<vtkLightVisibility> filter;
  filter->SetInputData(receivers);
  if (occluders)
  {
    filter->SetOccluderData(occluders);
  }
  const int lights = static_cast<int>(in.Int(0, in.OneIn(16) ? 40 : 3));
  for (int k = 0; k < lights; ++k)
  {
    vtkNew<vtkLight> light;
    light->SetPositional(in.Bool());
    const double x = in.Double(10.0), y = in.Double(10.0);
    light->SetPosition(x, y, in.Double(10.0));
    const double fx = in.Double(), fy = in.Double();
    light->SetFocalPoint(fx, fy, in.Double());
    light->SetIntensity(in.Double(2.0));
    light->SetConeAngle(in.Double(100.0));
    light->SetExponent(in.Double(10.0));
    filter->AddLight(light);
  }
  filter->SetAssociation(static_cast<int>(in.Int(-1, 2)));
  filter->SetAmbientOcclusionSamples(static_cast<int>(in.Int(-1, 8)));
  filter->SetAmbientOcclusionDistance(in.Double());
  filter->SetMinimumDistance(in.Double(1e-3));
  filter->Update();
  CheckOutput(filter, lights);
  // An in-place edit of the points, then the filter again: the output must follow.
  if (receivers->GetNumberOfPoints() > 0 && in.Bool())
  {
    const vtkIdType i = in.Int(0, receivers->GetNumberOfPoints() - 1);
    const double x = in.Double(), y = in.Double();
    receivers->GetPoints()->SetPoint(i, x, y, in.Double());
    receivers->GetPoints()->Modified();
    receivers->Modified();
    filter->Update();
    CheckOutput(filter, lights);
  }
  return 0;
}
