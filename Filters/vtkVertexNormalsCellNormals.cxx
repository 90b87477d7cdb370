// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVertexNormalsCellNormals.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkShadingNormalsCore.h"
#include "vtkVertexNormalsPoints.h"
#include "vtkVertexNormalsSMP.h"
#include "vtkVertexNormalsTopology.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace
{
using vtkShadingCore::Vec3;

// Unit normals of every cell (verts and lines get zero), computed in double.
template <typename PT>
struct CellNormalsWorker
{
  const PT* Pts;
  vtkPolyData* Mesh;
  vtkIdType NumVertsLines;
  vtkIdType NumPolys;
  const float* Fallback;
  float* Out;

  Vec3<double> Rel(vtkIdType i, vtkIdType o) const
  {
    const PT* p = this->Pts + 3 * i;
    const PT* q = this->Pts + 3 * o;
    return { static_cast<double>(p[0] - q[0]), static_cast<double>(p[1] - q[1]),
      static_cast<double>(p[2] - q[2]) };
  }

  void Initialize() {}

  void operator()(vtkIdType first, vtkIdType last)
  {
    // One list per call (a call covers thousands of cells): no vtkSMPThreadLocal to construct.
    vtkNew<vtkIdList> ids;
    vtkCellArray* polys = this->Mesh->GetPolys();
    vtkCellArray* strips = this->Mesh->GetStrips();
    for (vtkIdType c = first; c < last; ++c)
    {
      float* out = this->Out + 3 * (c + this->NumVertsLines);
      Vec3<double> n{ 0.0, 0.0, 0.0 };
      double ext2 = 0.0;
      if (c < this->NumPolys)
      {
        polys->GetCellAtId(c, ids);
        const vtkIdType np = ids->GetNumberOfIds();
        if (np >= 3)
        {
          const vtkIdType* p = ids->GetPointer(0);
          n = vtkShadingCore::NewellNormal(
            static_cast<int>(np), [&](int i) { return this->Rel(p[i], p[0]); });
          for (vtkIdType i = 1; i < np; ++i)
          {
            const Vec3<double> r = this->Rel(p[i], p[0]);
            ext2 = std::max(ext2, vtkShadingCore::Dot(r, r));
          }
        }
      }
      else
      {
        strips->GetCellAtId(c - this->NumPolys, ids);
        const vtkIdType np = ids->GetNumberOfIds();
        const vtkIdType* p = ids->GetPointer(0);
        for (vtkIdType i = 0; i + 2 < np; ++i)
        {
          const vtkIdType a = p[i], b = (i & 1) ? p[i + 2] : p[i + 1],
                          d = (i & 1) ? p[i + 1] : p[i + 2];
          const Vec3<double> e1 = this->Rel(b, a), e2 = this->Rel(d, a);
          const Vec3<double> x = vtkShadingCore::Cross(e1, e2);
          n = { n.x + x.x, n.y + x.y, n.z + x.z };
          ext2 = std::max(ext2, std::max(vtkShadingCore::Dot(e1, e1), vtkShadingCore::Dot(e2, e2)));
        }
      }
      const double len = std::sqrt(vtkShadingCore::Dot(n, n));
      if (len > vtkShadingCore::kDegenerate * ext2 && std::isfinite(len))
      {
        out[0] = static_cast<float>(n.x / len);
        out[1] = static_cast<float>(n.y / len);
        out[2] = static_cast<float>(n.z / len);
      }
      else
      {
        out[0] = this->Fallback[0];
        out[1] = this->Fallback[1];
        out[2] = this->Fallback[2];
      }
    }
  }
  void Reduce() {}
};

} // namespace

namespace vtkVertexNormalsPrivate
{
//------------------------------------------------------------------------------
vtkSmartPointer<vtkFloatArray> ComputeCellNormals(
  vtkPolyData* mesh, const PointsView& points, const float fallback[3])
{
  vtkCellArray* polys = mesh->GetPolys();
  vtkCellArray* strips = mesh->GetStrips();
  const vtkIdType numPolys = polys ? polys->GetNumberOfCells() : 0;
  const vtkIdType numStrips = strips ? strips->GetNumberOfCells() : 0;
  const vtkIdType numVertsLines = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  const vtkIdType numCells = mesh->GetNumberOfCells();
  auto cellNormals = vtkSmartPointer<vtkFloatArray>::New();
  cellNormals->SetName("Normals");
  cellNormals->SetNumberOfComponents(3);
  cellNormals->SetNumberOfTuples(numCells);
  float* cptr = cellNormals->GetPointer(0);
  std::fill(cptr, cptr + 3 * numVertsLines, 0.0f);
  points.Visit(
    [&](auto* pts)
    {
      using PT = std::remove_const_t<std::remove_pointer_t<decltype(pts)>>;
      CellNormalsWorker<PT> w;
      w.Pts = pts;
      w.Mesh = mesh;
      w.NumVertsLines = numVertsLines;
      w.NumPolys = numPolys;
      w.Fallback = fallback;
      w.Out = cptr;
      ForRange(0, numPolys + numStrips, 4096, kSerialChunks * kChunkCells, w);
    });
  return cellNormals;
}
} // namespace vtkVertexNormalsPrivate
