// SPDX-License-Identifier: BSD-3-Clause
// vtkVertexNormals on pieces of a mesh (ParaView under MPI): triangles after cells of other sizes,
// a piece whose ghost cells come last gets the whole mesh's normals bit for bit, and one ghost
// level more is asked of the input than of the filter.
#include "vtkVertexNormals.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace
{
const int kWeightings[] = { vtkVertexNormals::UNIFORM, vtkVertexNormals::AREA,
  vtkVertexNormals::ANGLE, vtkVertexNormals::MAX };

vtkSmartPointer<vtkPolyData> Normals(vtkPolyData* in, int weighting)
{
  vtkNew<vtkVertexNormals> f;
  f->SetInputData(in);
  f->SetWeighting(weighting);
  f->Update();
  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(f->GetOutput());
  return out;
}

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> s;
  s->SetThetaResolution(40);
  s->SetPhiResolution(21);
  s->SetCenter(0.3, -0.2, 0.1);
  s->Update();
  return s->GetOutput();
}

// Cells `cells` of `mesh` as a new poly data whose points are numbered in reverse order of first
// use (another numbering than the mesh's). `ids` maps new point ids to the mesh's.
vtkSmartPointer<vtkPolyData> Extract(
  vtkPolyData* mesh, const std::vector<vtkIdType>& cells, std::vector<vtkIdType>& ids)
{
  std::map<vtkIdType, vtkIdType> index;
  vtkNew<vtkIdList> pts;
  for (auto it = cells.rbegin(); it != cells.rend(); ++it)
  {
    mesh->GetCellPoints(*it, pts);
    for (vtkIdType k = 0; k < pts->GetNumberOfIds(); ++k)
    {
      if (index.emplace(pts->GetId(k), static_cast<vtkIdType>(index.size())).second)
      {
        ids.push_back(pts->GetId(k));
      }
    }
  }
  vtkNew<vtkPoints> points;
  for (vtkIdType id : ids)
  {
    points->InsertNextPoint(mesh->GetPoint(id));
  }
  vtkNew<vtkCellArray> polys;
  for (vtkIdType c : cells)
  {
    mesh->GetCellPoints(c, pts);
    polys->InsertNextCell(pts->GetNumberOfIds());
    for (vtkIdType k = 0; k < pts->GetNumberOfIds(); ++k)
    {
      polys->InsertCellPoint(index[pts->GetId(k)]);
    }
  }
  vtkSmartPointer<vtkPolyData> piece = vtkSmartPointer<vtkPolyData>::New();
  piece->SetPoints(points);
  piece->SetPolys(polys);
  return piece;
}
}

// Quads then triangles (a plane appended before a sphere): each chunk of triangles reads its own
// connectivity, so the sphere's normals are those of the sphere alone.
TEST(Pieces, TrianglesAfterQuads)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(16, 16);
  plane->SetCenter(0.0, 0.0, -3.0);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputConnection(plane->GetOutputPort());
  vtkSmartPointer<vtkPolyData> sphere = Sphere();
  append->AddInputData(sphere);
  append->Update();
  const vtkIdType offset = plane->GetOutput()->GetNumberOfPoints();
  for (int w : kWeightings)
  {
    vtkSmartPointer<vtkPolyData> both = Normals(append->GetOutput(), w);
    vtkSmartPointer<vtkPolyData> alone = Normals(sphere, w);
    for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
    {
      double a[3], b[3];
      both->GetPointData()->GetNormals()->GetTuple(offset + i, a);
      alone->GetPointData()->GetNormals()->GetTuple(i, b);
      ASSERT_EQ(a[0], b[0]) << vtkVertexNormals::GetWeightingAsString(w) << " point " << i;
      ASSERT_EQ(a[1], b[1]);
      ASSERT_EQ(a[2], b[2]);
    }
  }
}

// A piece (the cells with x < 0.3) plus one layer of ghost cells after it, points renumbered:
// the normals of the points of its own cells equal the whole mesh's, bit for bit, at every
// weighting; without the ghost layer the points on the cut differ.
TEST(Pieces, GhostLayerGivesTheWholeMeshNormals)
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere();
  mesh->BuildLinks();
  std::vector<vtkIdType> owned, ghosts;
  std::set<vtkIdType> ownedPoints;
  vtkNew<vtkIdList> pts;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double b[6];
    mesh->GetCellBounds(c, b);
    if (b[0] + b[1] < 0.6)
    {
      owned.push_back(c);
      mesh->GetCellPoints(c, pts);
      ownedPoints.insert(pts->begin(), pts->end());
    }
  }
  std::set<vtkIdType> ownedSet(owned.begin(), owned.end());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, pts);
    bool touches = false;
    for (vtkIdType p : *pts)
    {
      touches = touches || ownedPoints.count(p) != 0;
    }
    if (touches && !ownedSet.count(c))
    {
      ghosts.push_back(c);
    }
  }
  ASSERT_GT(owned.size(), 100u);
  ASSERT_GT(ghosts.size(), 10u);
  std::vector<vtkIdType> withGhosts = owned;
  withGhosts.insert(withGhosts.end(), ghosts.begin(), ghosts.end());
  for (int w : kWeightings)
  {
    vtkSmartPointer<vtkPolyData> whole = Normals(mesh, w);
    std::vector<vtkIdType> ids, bareIds;
    vtkSmartPointer<vtkPolyData> piece = Normals(Extract(mesh, withGhosts, ids), w);
    vtkSmartPointer<vtkPolyData> bare = Normals(Extract(mesh, owned, bareIds), w);
    int checked = 0, seams = 0;
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(ids.size()); ++i)
    {
      if (!ownedPoints.count(ids[i]))
      {
        continue;
      }
      double a[3], b[3];
      piece->GetPointData()->GetNormals()->GetTuple(i, a);
      whole->GetPointData()->GetNormals()->GetTuple(ids[i], b);
      EXPECT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2])
        << vtkVertexNormals::GetWeightingAsString(w) << " point " << ids[i];
      ++checked;
    }
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(bareIds.size()); ++i)
    {
      double a[3], b[3];
      bare->GetPointData()->GetNormals()->GetTuple(i, a);
      whole->GetPointData()->GetNormals()->GetTuple(bareIds[i], b);
      seams += (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) < std::cos(1.0 * M_PI / 180.0) ? 1 : 0;
    }
    EXPECT_EQ(checked, static_cast<int>(ownedPoints.size()));
    EXPECT_GT(seams, 10) << "without ghosts the cut's points see only half their faces";
  }
}

// Asked for piece 0 of 2 with one ghost level, the filter asks its input for two; serial, none.
TEST(Pieces, OneMoreGhostLevelUpstream)
{
  vtkNew<vtkSphereSource> s;
  vtkNew<vtkVertexNormals> f;
  f->SetInputConnection(s->GetOutputPort());
  using SDDP = vtkStreamingDemandDrivenPipeline;
  f->UpdatePiece(0, 2, 1);
  EXPECT_EQ(f->GetInputInformation()->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS()), 2);
  f->UpdatePiece(0, 1, 0);
  EXPECT_EQ(f->GetInputInformation()->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS()), 0);
}
