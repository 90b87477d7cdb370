// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the GoogleTest suites: error capture, mesh building, output checks.
#ifndef vtkShadingTestUtilities_h
#define vtkShadingTestUtilities_h

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>
#include <vector>

namespace vtkShadingTest
{

/// Records error and warning events of a vtkObject instead of printing them.
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
  }
  void Watch(vtkObject* o)
  {
    o->AddObserver(vtkCommand::ErrorEvent, this);
    o->AddObserver(vtkCommand::WarningEvent, this);
  }
  bool ErrorContains(const std::string& s) const
  {
    for (const auto& e : this->Errors)
    {
      if (e.find(s) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

/// A poly data from explicit points (double precision) and polygon cells.
inline vtkSmartPointer<vtkPolyData> MakeMesh(const std::vector<std::vector<double>>& points,
  const std::vector<std::vector<vtkIdType>>& cells, int pointType = VTK_DOUBLE)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataType(pointType);
  for (const auto& p : points)
  {
    pts->InsertNextPoint(p[0], p[1], p[2]);
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& c : cells)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  return pd;
}

/// True when every component of the array is finite.
inline bool AllFinite(vtkDataArray* a)
{
  if (!a)
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < a->GetNumberOfComponents(); ++k)
    {
      if (!std::isfinite(a->GetComponent(i, k)))
      {
        return false;
      }
    }
  }
  return true;
}

/// True when a and b are float arrays with the same values, bit for bit.
inline bool BitwiseEqual(vtkDataArray* a, vtkDataArray* b)
{
  auto* fa = vtkFloatArray::SafeDownCast(a);
  auto* fb = vtkFloatArray::SafeDownCast(b);
  return fa && fb && fa->GetNumberOfValues() == fb->GetNumberOfValues() &&
    std::memcmp(fa->GetPointer(0), fb->GetPointer(0), sizeof(float) * fa->GetNumberOfValues()) == 0;
}

/// Angle in radians between two 3-vectors (accurate at small angles).
inline double Angle(const double a[3], const double b[3])
{
  const double c[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
    a[0] * b[1] - a[1] * b[0] };
  return std::atan2(
    std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

/// Largest angle (radians) between two normal arrays of the same size.
inline double MaxAngle(vtkDataArray* a, vtkDataArray* b)
{
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    double u[3], v[3];
    a->GetTuple(i, u);
    b->GetTuple(i, v);
    const double ang = Angle(u, v);
    worst = ang > worst ? ang : worst;
  }
  return worst;
}

} // namespace vtkShadingTest

#endif
