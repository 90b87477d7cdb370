// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkShadingStudyMetrics.h
 * @brief  Image error of the accuracy-cost study (VTK-free): RMSE and maximum absolute error in
 *         [0, 1] radiance, split into interior shading error and silhouette (coverage) error.
 *
 * Both images are RGB (3 values per pixel, same size and pixel order) with a coverage mask (1
 * where a surface covers the pixel); uncovered pixels hold the background colour.
 *
 * - silhouette pixels: where the two coverages differ, or within one pixel (8-neighbourhood) of
 *   the truth's silhouette (a truth pixel whose coverage differs from a neighbour's);
 * - interior pixels: covered in both images and not silhouette pixels;
 * - pixels uncovered in both and away from the silhouette are background and not counted.
 *
 * RMSE = sqrt(mean over the counted pixels and their 3 channels of the squared difference); the
 * maximum is over the same values. The overall figures are over interior and silhouette pixels
 * together.
 */
#ifndef vtkShadingStudyMetrics_h
#define vtkShadingStudyMetrics_h

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace vtkShadingStudy
{

struct ErrorStats
{
  double RMSE = 0.0;
  double Max = 0.0;
  double InteriorRMSE = 0.0;
  double InteriorMax = 0.0;
  double SilhouetteRMSE = 0.0;
  double SilhouetteMax = 0.0;
  long InteriorPixels = 0;
  long SilhouettePixels = 0;
};

/// The RMSE of uniform rounding to 8 bits, 1 / (255 sqrt(12)): the floor of an 8-bit image.
inline double QuantisationFloor()
{
  return 1.0 / (255.0 * std::sqrt(12.0));
}

/// The rounding floor of a read-back (results.csv's `readback`): the RMSE of uniform rounding to
/// its spacing below 1, spacing / sqrt(12): uint8 1/255 (QuantisationFloor), float32 2^-24,
/// float64 2^-53; 0 for anything else.
inline double ReadbackFloor(const std::string& readback)
{
  const double spacing = readback == "uint8"
    ? 1.0 / 255.0
    : (readback == "float32" ? std::ldexp(1.0, -24)
                             : (readback == "float64" ? std::ldexp(1.0, -53) : 0.0));
  return spacing / std::sqrt(12.0);
}

/// 1 where a pixel is a silhouette pixel of the comparison (see the file comment).
inline std::vector<unsigned char> SilhouetteMask(int w, int h,
  const std::vector<unsigned char>& truthCoverage, const std::vector<unsigned char>& testCoverage)
{
  std::vector<unsigned char> mask(static_cast<size_t>(w) * h, 0);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const size_t p = static_cast<size_t>(j) * w + i;
      const bool t = truthCoverage[p] != 0;
      bool edge = t != (testCoverage[p] != 0);
      for (int dj = -1; dj <= 1 && !edge; ++dj)
      {
        for (int di = -1; di <= 1 && !edge; ++di)
        {
          const int x = i + di, y = j + dj;
          if (x < 0 || y < 0 || x >= w || y >= h)
          {
            continue;
          }
          edge = (truthCoverage[static_cast<size_t>(y) * w + x] != 0) != t;
        }
      }
      mask[p] = edge ? 1 : 0;
    }
  }
  return mask;
}

inline ErrorStats CompareImages(int w, int h, const std::vector<double>& truthRGB,
  const std::vector<unsigned char>& truthCoverage, const std::vector<double>& testRGB,
  const std::vector<unsigned char>& testCoverage)
{
  ErrorStats s;
  const std::vector<unsigned char> sil = SilhouetteMask(w, h, truthCoverage, testCoverage);
  double sumInterior = 0.0, sumSilhouette = 0.0;
  for (size_t p = 0; p < static_cast<size_t>(w) * h; ++p)
  {
    const bool silhouette = sil[p] != 0;
    const bool interior = !silhouette && truthCoverage[p] && testCoverage[p];
    if (!silhouette && !interior)
    {
      continue;
    }
    double sum = 0.0, mx = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double d = std::abs(testRGB[3 * p + k] - truthRGB[3 * p + k]);
      sum += d * d;
      mx = std::max(mx, d);
    }
    if (silhouette)
    {
      sumSilhouette += sum;
      s.SilhouetteMax = std::max(s.SilhouetteMax, mx);
      ++s.SilhouettePixels;
    }
    else
    {
      sumInterior += sum;
      s.InteriorMax = std::max(s.InteriorMax, mx);
      ++s.InteriorPixels;
    }
  }
  const long n = s.InteriorPixels + s.SilhouettePixels;
  s.InteriorRMSE = s.InteriorPixels ? std::sqrt(sumInterior / (3.0 * s.InteriorPixels)) : 0.0;
  s.SilhouetteRMSE =
    s.SilhouettePixels ? std::sqrt(sumSilhouette / (3.0 * s.SilhouettePixels)) : 0.0;
  s.RMSE = n ? std::sqrt((sumInterior + sumSilhouette) / (3.0 * n)) : 0.0;
  s.Max = std::max(s.InteriorMax, s.SilhouetteMax);
  return s;
}

} // namespace vtkShadingStudy

#endif
