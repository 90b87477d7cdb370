// SPDX-License-Identifier: BSD-3-Clause
// vtkBlinnPhongVisibilityStage at Fragment: the pixels' shading points, from the rasterizer or
// from primary rays (see vtkBlinnPhongVisibilityStage.h).
#include "vtkBlinnPhongVisibilityBatch.h"
#include "vtkBlinnPhongVisibilityStage.h"
#include "vtkShadingShadowCulling.h"

#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"

#include <atomic>
#include <cmath>

using vtkBlinnPhongVisibility::TraceInBlocks;
using vtkBlinnPhongVisibility::VisibilityBatch;

namespace
{
// What a table of pixels depends on: the composite projection, the eye, parallel or not, and
// the viewport.
std::vector<double> ViewKey(
  const double matrix[16], const glm::dvec3& eye, bool parallel, const int viewport[4])
{
  std::vector<double> view(matrix, matrix + 16);
  view.insert(view.end(), { eye.x, eye.y, eye.z, parallel ? 1.0 : 0.0 });
  view.insert(view.end(), viewport, viewport + 4);
  return view;
}

// The columns of m (VTK's matrices are row-major).
void Columns(vtkMatrix4x4* m, glm::dvec4 col[4])
{
  for (int c = 0; c < 4; ++c)
  {
    col[c] = glm::dvec4(
      m->GetElement(0, c), m->GetElement(1, c), m->GetElement(2, c), m->GetElement(3, c));
  }
}
}

//------------------------------------------------------------------------------
// Fragment: each pixel centre's ray (the inverse of the camera's composite projection, so
// perspective, parallel and off-axis cameras all work), a row at a time; its surface point on the
// triangle the rasterizer drew there (the first layer, `raster`) or at its primary hit (the
// other layers, or every one without the rasterizer); then the visibility of each point. A table
// traced for the same camera and viewport is reused whole.
void vtkBlinnPhongVisibilityStage::TracePixels(
  vtkRenderer* ren, Table* table, bool raster, Counters& counters)
{
  const vtkShadingCore::RayService& rays = *this->Rays;
  vtkCamera* cam = ren->GetActiveCamera();
  const glm::dvec3 eye(cam->GetPosition()[0], cam->GetPosition()[1], cam->GetPosition()[2]);
  const int w = this->Viewport[2], h = this->Viewport[3];
  vtkNew<vtkMatrix4x4> inv;
  inv->DeepCopy(cam->GetCompositeProjectionTransformMatrix(
    h > 0 ? static_cast<double>(w) / h : 1.0, -1.0, 1.0));
  const bool parallel = cam->GetParallelProjection() != 0;
  std::vector<double> view = ViewKey(inv->GetData(), eye, parallel, this->Viewport);
  std::vector<float>& target = table ? table->Data : this->Values;
  this->UploadData = &target;
  if (this->ReusePixels(table, view, counters))
  {
    return;
  }
  const bool rasterized =
    raster && this->RasterLayer(ren, inv->GetData(), parallel ? nullptr : &eye);
  counters.HiddenTriangles += rasterized ? this->Raster.GetNumberOfHiddenTriangles() : 0;
  inv->Invert();
  glm::dvec4 col[4];
  Columns(inv, col);
  const size_t stride = static_cast<size_t>(this->Stride);
  float* out = target.data();
  std::atomic<long long> points(0), rasterPoints(0);
  // Without AO, a pixel on a triangle no shadow can reach (shadow culling) keeps its 1s: no
  // point is rebuilt there.
  const bool shadowsOnly = !(rays.GetScene().AOSamples > 0 && rays.GetScene().Terms.Ambient);
  const uint32_t* freeCells = shadowsOnly ? rays.GetShadowFreeCells() : nullptr;
  const uint32_t triangles = static_cast<uint32_t>(rays.GetNumberOfTriangles());
  using vtkShadingCore::ShadowCulling;
  const vtkIdType layers = static_cast<vtkIdType>(this->PixelLayers.size());
  counters.Rays += TraceInBlocks(rays, 0, h * layers,
    [&](VisibilityBatch& batch, vtkIdType r0, vtkIdType r1)
    {
      std::vector<glm::dvec3> origins(w), directions(w);
      std::vector<vtkShadingCore::PrimaryHit> hits(w);
      std::vector<int> column(w);
      // This task's points, rasterized ones, and those no shadow reaches (one atomic add each).
      long long found = 0, drawn = 0, unshadowed = 0;
      for (vtkIdType r = r0; r < r1; ++r)
      {
        // Row j of layer r / h: the opaque meshes, or one translucent mesh.
        const vtkIdType j = r % h, layer = r / h;
        const size_t row = (static_cast<size_t>(layer) * h + j) * w;
        std::fill(out + row * stride, out + (row + w) * stride, 1.0f); // (each task its rows)
        const uint32_t* ids = rasterized && layer == 0 ? &this->PixelIds[size_t(j) * w] : nullptr;
        // The row's near and far points are affine in x: inv (x, y, -+1, 1) = x c0 + base.
        const double y = 2.0 * (j + 0.5) / h - 1.0;
        const glm::dvec4 nearBase = y * col[1] - col[2] + col[3];
        const glm::dvec4 farBase = y * col[1] + col[2] + col[3];
        size_t n = 0;
        for (int i = 0; i < w; ++i)
        {
          if (ids && (ids[i] == 0 || ids[i] > triangles))
          {
            continue; // the rasterizer found nothing there
          }
          if (ids && freeCells && freeCells[ids[i] - 1] == ShadowCulling::AllCells)
          {
            ++unshadowed; // on a triangle no shadow reaches: its 1s stay
            ++drawn;
            continue;
          }
          const double x = 2.0 * (i + 0.5) / w - 1.0;
          const glm::dvec4 a = x * col[0] + nearBase, b = x * col[0] + farBase;
          const glm::dvec3 na = glm::dvec3(a) / a.w;
          const glm::dvec3 d = glm::dvec3(b) / b.w - na;
          const double len = glm::length(d);
          if (!(len > 0.0) || !std::isfinite(len))
          {
            ++batch.Counts.Skipped;
            continue;
          }
          origins[n] = parallel ? na : eye;
          directions[n] = d / len;
          column[n] = i;
          ++n;
        }
        if (ids)
        {
          for (size_t k = 0; k < n; ++k)
          {
            hits[k] = rays.HitOnTriangle(
              static_cast<int32_t>(ids[column[k]] - 1), origins[k], directions[k]);
          }
          drawn += static_cast<long long>(n);
        }
        else
        {
          rays.TracePrimary(origins.data(), directions.data(), n, hits.data(), batch.Counts,
            this->PixelLayers[layer]);
        }
        for (size_t k = 0; k < n; ++k)
        {
          const size_t pix = row + column[k];
          // No point where culling decides: a cell of its triangle no shadow reaches (its 1s
          // stay), or one where it decides every light (DecidedShadows writes the values).
          if (hits[k].Mesh < 0 ||
            (ids && freeCells &&
              (ShadowCulling::Covers(
                 freeCells[ids[column[k]] - 1], ShadowCulling::Cell(hits[k].B)) ||
                rays.DecidedShadows(hits[k], origins[k], out + pix * stride, batch.Counts))))
          {
            unshadowed += hits[k].Mesh >= 0 ? 1 : 0;
            continue;
          }
          const uint64_t key = static_cast<uint64_t>(pix) | (uint64_t(1) << 63);
          batch.Add(rays.FragmentShadePoint(hits[k], origins[k], key), out + pix * stride);
          ++found;
        }
      }
      points += found + unshadowed;
      rasterPoints += drawn;
    });
  counters.RasterPoints += rasterPoints;
  this->KeepPixels(table, std::move(view), points);
}

//------------------------------------------------------------------------------
// Whether `table` holds the pixels of camera and viewport `view` already: then they are the
// frame's (counted as cached), and nothing is traced.
bool vtkBlinnPhongVisibilityStage::ReusePixels(
  const Table* table, const std::vector<double>& view, Counters& counters)
{
  if (!table || !table->Valid || table->ViewKey != view)
  {
    return false;
  }
  counters.CachedPoints += table->ValidPoints;
  this->UploadStamp = table->Stamp;
  return true;
}

//------------------------------------------------------------------------------
// After TracePixels traced `points` points for camera and viewport `view`: the table (or,
// without the cache, the stage's own buffer) holds them, under a new stamp.
void vtkBlinnPhongVisibilityStage::KeepPixels(
  Table* table, std::vector<double>&& view, long long points)
{
  if (table)
  {
    table->Valid = true;
    table->ViewKey = std::move(view);
    table->ValidPoints = points;
    table->Stamp = this->Cache.NextStamp();
    this->UploadStamp = table->Stamp;
  }
  else
  {
    this->ValuesStamp = this->Cache.NextStamp();
    this->UploadStamp = this->ValuesStamp;
  }
}

//------------------------------------------------------------------------------
// The first pixel layer's triangles from the rasterizer (PixelIds): the drawn meshes of that
// layer (all, or the opaque ones; never the occluders, which are not drawn here).
bool vtkBlinnPhongVisibilityStage::RasterLayer(
  vtkRenderer* ren, const double worldToClip[16], const glm::dvec3* eye)
{
  std::vector<int32_t> meshes;
  for (size_t k = 0; k < this->Traced.size(); ++k)
  {
    if (this->PixelLayers[0] == vtkShadingCore::RayService::AllMeshes ||
      this->TracedOpacities[k] >= 1.0)
    {
      meshes.push_back(static_cast<int32_t>(k));
    }
  }
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  this->Rays->PrepareBackFaces();
  return !meshes.empty() &&
    this->Raster.Render(win, *this->Rays, this->SceneStamp, meshes, worldToClip, this->Viewport[2],
      this->Viewport[3], this->PixelIds, eye);
}
