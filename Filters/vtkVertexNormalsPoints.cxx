// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVertexNormalsPoints.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkShadingNormalsCore.h"
#include "vtkVertexNormalsSMP.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace
{
// Points per piece of the scan; each piece has its own bounds and count (no thread locals: a
// vtkSMPThreadLocal costs system calls to construct in VTK 9.1).
constexpr vtkIdType kScanPiece = 65536;

struct PieceScan
{
  std::array<double, 6> Bounds;
  vtkIdType NonFinite;
};

// Finite check and bounds of the points, one piece of kScanPiece points per index.
template <typename PT>
struct PointScan
{
  const PT* Pts;
  vtkIdType Count;
  PieceScan* Pieces;

  void Initialize() {}
  void operator()(vtkIdType firstPiece, vtkIdType lastPiece)
  {
    for (vtkIdType k = firstPiece; k < lastPiece; ++k)
    {
      PieceScan& piece = this->Pieces[k];
      const double inf = std::numeric_limits<double>::infinity();
      piece.Bounds = { inf, -inf, inf, -inf, inf, -inf };
      piece.NonFinite = 0;
      this->Scan(k * kScanPiece, std::min(this->Count, (k + 1) * kScanPiece), piece);
    }
  }
  void Reduce() {}

  void Scan(vtkIdType first, vtkIdType last, PieceScan& piece)
  {
#if VTKSHADING_CORE_SSE2
    if (std::is_same<PT, float>::value)
    {
      this->ScanSSE(reinterpret_cast<const float*>(this->Pts), first, last, piece);
      return;
    }
#endif
    std::array<double, 6>& b = piece.Bounds;
    PT lo[3] = { static_cast<PT>(b[0]), static_cast<PT>(b[2]), static_cast<PT>(b[4]) };
    PT hi[3] = { static_cast<PT>(b[1]), static_cast<PT>(b[3]), static_cast<PT>(b[5]) };
    vtkIdType bad = 0;
    for (vtkIdType i = first; i < last; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        const PT v = this->Pts[3 * i + k];
        bad += std::isfinite(v) ? 0 : 1;
        lo[k] = v < lo[k] ? v : lo[k];
        hi[k] = v > hi[k] ? v : hi[k];
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      b[2 * k] = lo[k];
      b[2 * k + 1] = hi[k];
    }
    piece.NonFinite += bad;
  }
#if VTKSHADING_CORE_SSE2
  // Four points (12 floats) at a time: lanes hold (x y z x)(y z x y)(z x y z).
  void ScanSSE(const float* pts, vtkIdType first, vtkIdType last, PieceScan& piece)
  {
    std::array<double, 6>& b = piece.Bounds;
    const float inf = std::numeric_limits<float>::infinity();
    __m128 lo[3], hi[3], bad = _mm_setzero_ps();
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = _mm_set1_ps(inf);
      hi[k] = _mm_set1_ps(-inf);
    }
    vtkIdType i = first;
    for (; i + 4 <= last; i += 4)
    {
      for (int k = 0; k < 3; ++k)
      {
        const __m128 v = _mm_loadu_ps(pts + 3 * i + 4 * k);
        // v - v is 0 for finite values and NaN for NaN or Inf.
        bad = _mm_or_ps(bad, _mm_cmpunord_ps(_mm_sub_ps(v, v), _mm_sub_ps(v, v)));
        lo[k] = _mm_min_ps(lo[k], v);
        hi[k] = _mm_max_ps(hi[k], v);
      }
    }
    alignas(16) float l[3][4], h[3][4];
    for (int k = 0; k < 3; ++k)
    {
      _mm_store_ps(l[k], lo[k]);
      _mm_store_ps(h[k], hi[k]);
    }
    vtkIdType nonFinite = _mm_movemask_ps(bad) ? 1 : 0;
    for (int lane = 0; lane < 12; ++lane)
    {
      const int comp = lane % 3;
      b[2 * comp] = std::min(b[2 * comp], static_cast<double>(l[lane / 4][lane % 4]));
      b[2 * comp + 1] = std::max(b[2 * comp + 1], static_cast<double>(h[lane / 4][lane % 4]));
    }
    for (; i < last; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        const float v = pts[3 * i + k];
        nonFinite += std::isfinite(v) ? 0 : 1;
        b[2 * k] = std::min(b[2 * k], static_cast<double>(v));
        b[2 * k + 1] = std::max(b[2 * k + 1], static_cast<double>(v));
      }
    }
    piece.NonFinite += nonFinite;
  }
#endif
};
} // namespace

namespace vtkVertexNormalsPrivate
{
//------------------------------------------------------------------------------
PointsView MakePointsView(vtkPoints* points)
{
  vtkDataArray* ptData = points->GetData();
  PointsView view;
  view.Hold = ptData;
  const bool isFloat = vtkFloatArray::FastDownCast(ptData) != nullptr;
  const bool isDouble = vtkDoubleArray::FastDownCast(ptData) != nullptr;
  if ((!isFloat && !isDouble) || ptData->GetNumberOfComponents() != 3)
  {
    vtkNew<vtkDoubleArray> converted;
    converted->DeepCopy(ptData);
    view.Hold = converted;
  }
  view.IsFloat = vtkFloatArray::FastDownCast(view.Hold) != nullptr;
  view.Data = view.Hold->GetVoidPointer(0);
  view.Count = points->GetNumberOfPoints();
  return view;
}

//------------------------------------------------------------------------------
PointsScan ScanPoints(const PointsView& points)
{
  PointsScan result;
  double* bounds = result.Bounds;
  bounds[0] = bounds[2] = bounds[4] = std::numeric_limits<double>::infinity();
  bounds[1] = bounds[3] = bounds[5] = -std::numeric_limits<double>::infinity();
  const vtkIdType numPieces = (points.Count + kScanPiece - 1) / kScanPiece;
  std::vector<PieceScan> pieces(numPieces);
  points.Visit(
    [&](auto* pts)
    {
      using PT = std::remove_const_t<std::remove_pointer_t<decltype(pts)>>;
      PointScan<PT> scan{ pts, points.Count, pieces.data() };
      ForRange(0, numPieces, 1, 1, scan);
    });
  for (const PieceScan& piece : pieces)
  {
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] = std::min(bounds[2 * k], piece.Bounds[2 * k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], piece.Bounds[2 * k + 1]);
    }
    result.NonFinite += piece.NonFinite;
  }
  return result;
}
} // namespace vtkVertexNormalsPrivate
