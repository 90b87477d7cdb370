// SPDX-License-Identifier: BSD-3-Clause
// vtkLightVisibility's hard cases: no shadow acne far from the origin or under a grazing light
// (the ray origins are offset by an error bound, not an epsilon), a light on the surface, and
// huge coordinates.
#include "vtkLightVisibility.h"

#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
// A 64 x 64 triangulated plane through `origin`, tilted 30 degrees about x, with its normal; its
// points are doubles, so it stays planar far from the origin.
vtkSmartPointer<vtkPolyData> TiltedPlane(double origin, double normal[3])
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1.0, -1.0, 0.0);
  plane->SetPoint1(1.0, -1.0, 0.0);
  plane->SetPoint2(-1.0, 1.0, 0.0);
  plane->SetResolution(64, 64);
  plane->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION); // a plane, not float bumps
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkTransform> t;
  t->PostMultiply();
  t->RotateX(30.0);
  t->Translate(origin, origin, origin);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputConnection(tri->GetOutputPort());
  move->SetTransform(t);
  move->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  move->Update();
  double z[3] = { 0.0, 0.0, 1.0 };
  t->Identity();
  t->RotateX(30.0);
  t->TransformVector(z, normal);
  return move->GetOutput();
}

// Counts the zeros of component 0 of `name` in `data`.
vtkIdType Zeros(vtkDataSetAttributes* data, const char* name)
{
  vtkFloatArray* a = vtkFloatArray::SafeDownCast(data->GetArray(name));
  EXPECT_NE(a, nullptr) << name;
  vtkIdType zeros = 0;
  for (vtkIdType i = 0; a && i < a->GetNumberOfTuples(); ++i)
  {
    zeros += a->GetValue(i * a->GetNumberOfComponents()) == 0.0f ? 1 : 0;
  }
  return zeros;
}
}

TEST(LightVisibilityHardCases, NoAcneFarFromTheOriginUnderAGrazingLight)
{
  // A plane lit 1 degree above its surface (directional) and from a point light 1 degree above
  // it, and AO: every point and cell sees both lights and the whole open hemisphere.
  for (double origin : { 0.0, 1e3, 1e5 })
  {
    double n[3];
    vtkSmartPointer<vtkPolyData> plane = TiltedPlane(origin, n);
    // Along the plane (its x axis is unrotated) and 1 degree above it.
    const double a = 1.0 * 3.14159265358979323846 / 180.0;
    const double dir[3] = { std::cos(a) + std::sin(a) * n[0], std::sin(a) * n[1],
      std::sin(a) * n[2] };
    for (int association : { vtkLightVisibility::POINTS, vtkLightVisibility::CELLS })
    {
      vtkNew<vtkLightVisibility> f;
      f->SetInputData(plane);
      f->SetAssociation(association);
      vtkNew<vtkLight> sun;
      sun->SetPositional(false);
      sun->SetFocalPoint(origin, origin, origin);
      sun->SetPosition(origin + dir[0], origin + dir[1], origin + dir[2]);
      f->AddLight(sun);
      vtkNew<vtkLight> bulb;
      bulb->SetPositional(true);
      bulb->SetConeAngle(180.0);
      bulb->SetPosition(origin + 50.0 * dir[0], origin + 50.0 * dir[1], origin + 50.0 * dir[2]);
      f->AddLight(bulb);
      f->SetAmbientOcclusionSamples(16);
      f->Update();
      vtkDataSetAttributes* data = association == vtkLightVisibility::POINTS
        ? static_cast<vtkDataSetAttributes*>(f->GetOutput()->GetPointData())
        : static_cast<vtkDataSetAttributes*>(f->GetOutput()->GetCellData());
      vtkFloatArray* vis = vtkFloatArray::SafeDownCast(data->GetArray("LightVisibility"));
      vtkFloatArray* ao = vtkFloatArray::SafeDownCast(data->GetArray("AmbientOcclusion"));
      ASSERT_NE(vis, nullptr);
      ASSERT_NE(ao, nullptr);
      vtkIdType shadowed = 0, occluded = 0;
      for (vtkIdType i = 0; i < vis->GetNumberOfTuples(); ++i)
      {
        shadowed += (vis->GetTypedComponent(i, 0) != 1.0f) + (vis->GetTypedComponent(i, 1) != 1.0f);
        occluded += ao->GetValue(i) != 1.0f ? 1 : 0;
      }
      EXPECT_EQ(shadowed, 0) << "offset " << origin << " association " << association;
      EXPECT_EQ(occluded, 0) << "offset " << origin << " association " << association;
      EXPECT_GT(f->GetNumberOfRaysLastExecute(), 0);
      EXPECT_EQ(f->GetNumberOfInvalidPointsLastExecute(), 0);
    }
  }
}

TEST(LightVisibilityHardCases, ALightOnTheSurfaceStaysFinite)
{
  double n[3];
  vtkSmartPointer<vtkPolyData> plane = TiltedPlane(0.0, n);
  vtkNew<vtkLightVisibility> f;
  f->SetInputData(plane);
  vtkNew<vtkLight> bulb;
  bulb->SetPositional(true);
  bulb->SetConeAngle(180.0);
  double p[3];
  plane->GetPoint(plane->GetNumberOfPoints() / 2, p);
  bulb->SetPosition(p); // exactly at a point of the mesh
  f->AddLight(bulb);
  f->Update();
  vtkFloatArray* irr =
    vtkFloatArray::SafeDownCast(f->GetOutput()->GetPointData()->GetArray("Irradiance"));
  ASSERT_NE(irr, nullptr);
  for (vtkIdType i = 0; i < irr->GetNumberOfTuples(); ++i)
  {
    ASSERT_TRUE(std::isfinite(irr->GetValue(i))) << i;
    ASSERT_GE(irr->GetValue(i), 0.0f) << i;
  }
  // The plane's own points lie in the light's plane: n.l is 0 up to the float normals' rounding
  // (~6e-8) times 1/r^2 (at most 32^2 at the nearest neighbour), so nothing is lit beyond that;
  // the point under the light itself (r = 0) gets exactly 0.
  float most = 0.0f;
  for (vtkIdType i = 0; i < irr->GetNumberOfTuples(); ++i)
  {
    most = std::max(most, irr->GetValue(i));
  }
  EXPECT_LT(most, 1e-4f);
  EXPECT_EQ(irr->GetValue(plane->GetNumberOfPoints() / 2), 0.0f);
}

TEST(LightVisibilityHardCases, HugeCoordinatesGiveFiniteValues)
{
  double n[3];
  vtkSmartPointer<vtkPolyData> plane = TiltedPlane(1e15, n);
  vtkNew<vtkLightVisibility> f;
  f->SetInputData(plane);
  vtkNew<vtkLight> sun;
  sun->SetPositional(false);
  sun->SetFocalPoint(0.0, 0.0, 0.0);
  sun->SetPosition(n);
  f->AddLight(sun);
  f->SetAmbientOcclusionSamples(4);
  f->Update();
  vtkPointData* pd = f->GetOutput()->GetPointData();
  for (const char* name : { "LightVisibility", "Irradiance", "AmbientOcclusion" })
  {
    vtkFloatArray* a = vtkFloatArray::SafeDownCast(pd->GetArray(name));
    ASSERT_NE(a, nullptr) << name;
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      ASSERT_TRUE(std::isfinite(a->GetValue(i))) << name << " " << i;
    }
  }
  // Facing the light head on, unoccluded: irradiance I cos 0 = 1 everywhere.
  EXPECT_EQ(Zeros(pd, "LightVisibility"), 0);
}

TEST(LightVisibilityHardCases, KeepsItsSceneWhileTheGeometryIsUnchanged)
{
  double n[3];
  vtkSmartPointer<vtkPolyData> plane = TiltedPlane(0.0, n);
  vtkNew<vtkPlaneSource> blockerSource; // a square above the middle of the plane
  blockerSource->SetCenter(0.0, 0.0, 0.0);
  blockerSource->SetNormal(n);
  vtkNew<vtkTransform> lift;
  lift->Translate(0.5 * n[0], 0.5 * n[1], 0.5 * n[2]);
  vtkNew<vtkTransformPolyDataFilter> blocker;
  blocker->SetInputConnection(blockerSource->GetOutputPort());
  blocker->SetTransform(lift);
  blocker->Update();

  vtkNew<vtkLight> sun;
  sun->SetPositional(false);
  sun->SetFocalPoint(0.0, 0.0, 0.0);
  sun->SetPosition(n);
  vtkNew<vtkLightVisibility> f;
  f->SetInputData(plane);
  f->SetOccluderData(blocker->GetOutput());
  f->AddLight(sun);
  f->Update();
  EXPECT_EQ(f->GetNumberOfBVHBuilds(), 1);

  // A light change re-traces on the same scene, and gives what a fresh filter gives.
  sun->SetPosition(n[0] + 0.3, n[1], n[2]);
  sun->SetIntensity(2.0);
  f->Update();
  EXPECT_EQ(f->GetNumberOfBVHBuilds(), 1);
  vtkNew<vtkLightVisibility> fresh;
  fresh->SetInputData(plane);
  fresh->SetOccluderData(blocker->GetOutput());
  fresh->AddLight(sun);
  fresh->Update();
  for (const char* name : { "LightVisibility", "Irradiance" })
  {
    vtkFloatArray* a = vtkFloatArray::SafeDownCast(f->GetOutput()->GetPointData()->GetArray(name));
    vtkFloatArray* b =
      vtkFloatArray::SafeDownCast(fresh->GetOutput()->GetPointData()->GetArray(name));
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    ASSERT_EQ(a->GetNumberOfValues(), b->GetNumberOfValues());
    vtkIdType differ = 0;
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
    {
      differ += a->GetValue(i) != b->GetValue(i) ? 1 : 0;
    }
    EXPECT_EQ(differ, 0) << name;
  }
  EXPECT_GT(Zeros(f->GetOutput()->GetPointData(), "LightVisibility"), 0); // the blocker shadows

  // AO settings alone: no rebuild either. Moving the occluders, changing the receivers or the
  // association: one rebuild each.
  f->SetAmbientOcclusionSamples(4);
  f->Update();
  EXPECT_EQ(f->GetNumberOfBVHBuilds(), 1);
  lift->Translate(0.0, 0.0, 0.1);
  blocker->Update();
  f->Update();
  EXPECT_EQ(f->GetNumberOfBVHBuilds(), 2);
  plane->GetPoints()->SetPoint(0, -1.0, -1.0, 0.01);
  plane->GetPoints()->Modified();
  f->Update();
  EXPECT_EQ(f->GetNumberOfBVHBuilds(), 3);
  f->SetAssociationToCells();
  f->Update();
  EXPECT_EQ(f->GetNumberOfBVHBuilds(), 4);
  f->Update();
  EXPECT_EQ(f->GetNumberOfBVHBuilds(), 4);
}
