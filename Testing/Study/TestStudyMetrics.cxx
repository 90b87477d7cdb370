// SPDX-License-Identifier: BSD-3-Clause
// The study's error metrics (Examples/Study/vtkShadingStudyMetrics.h): known perturbations give
// the RMSE and maximum they must, split into interior and silhouette pixels; the 8-bit floor.
#include "vtkShadingStudyMetrics.h"
#include "vtkShadingStudyTruth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace vtkShadingStudy;

namespace
{
// A w x h image: a disc of radius r (pixel centres) with colour c on black.
struct Img
{
  int W, H;
  std::vector<double> RGB;
  std::vector<unsigned char> Cov;
};

Img Disc(int w, int h, double cx, double cy, double r, double c)
{
  Img im{ w, h, std::vector<double>(3 * w * h, 0.0), std::vector<unsigned char>(w * h, 0) };
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double dx = i + 0.5 - cx, dy = j + 0.5 - cy;
      if (dx * dx + dy * dy <= r * r)
      {
        const int p = j * w + i;
        im.Cov[p] = 1;
        for (int k = 0; k < 3; ++k)
        {
          im.RGB[3 * p + k] = c;
        }
      }
    }
  }
  return im;
}

ErrorStats Cmp(const Img& truth, const Img& test)
{
  return CompareImages(truth.W, truth.H, truth.RGB, truth.Cov, test.RGB, test.Cov);
}
}

TEST(StudyMetrics, IdenticalImagesHaveNoError)
{
  const Img t = Disc(64, 48, 30.0, 20.0, 15.0, 0.6);
  const ErrorStats e = Cmp(t, t);
  EXPECT_EQ(e.RMSE, 0.0);
  EXPECT_EQ(e.Max, 0.0);
  EXPECT_GT(e.InteriorPixels, 500);
  EXPECT_GT(e.SilhouettePixels, 100);
}

TEST(StudyMetrics, SilhouetteBandIsOnePixelAroundTheTruthEdge)
{
  // A 10 x 10 square in a 30 x 30 image: the band is the square's outer ring of 12 x 12 minus
  // its inner 8 x 8: 144 - 64 = 80 pixels.
  Img t{ 30, 30, std::vector<double>(2700, 0.0), std::vector<unsigned char>(900, 0) };
  for (int j = 10; j < 20; ++j)
  {
    for (int i = 10; i < 20; ++i)
    {
      t.Cov[j * 30 + i] = 1;
      t.RGB[3 * (j * 30 + i)] = 0.5;
    }
  }
  const std::vector<unsigned char> band = SilhouetteMask(30, 30, t.Cov, t.Cov);
  int n = 0;
  for (unsigned char b : band)
  {
    n += b;
  }
  EXPECT_EQ(n, 80);
  const ErrorStats e = Cmp(t, t);
  EXPECT_EQ(e.SilhouettePixels, 80);
  EXPECT_EQ(e.InteriorPixels, 64);
}

// Every interior pixel off by +d in one channel and -d in another, the third exact:
// interior RMSE = d sqrt(2/3), max = d; silhouette untouched.
TEST(StudyMetrics, InteriorPerturbationGivesExactRMSE)
{
  const Img t = Disc(96, 80, 48.0, 40.0, 30.0, 0.5);
  const std::vector<unsigned char> band = SilhouetteMask(t.W, t.H, t.Cov, t.Cov);
  const double d = 0.0625; // exact in binary
  Img test = t;
  long interior = 0, silhouette = 0;
  for (int p = 0; p < t.W * t.H; ++p)
  {
    if (band[p])
    {
      ++silhouette;
    }
    else if (t.Cov[p])
    {
      test.RGB[3 * p + 0] += d;
      test.RGB[3 * p + 1] -= d;
      ++interior;
    }
  }
  const ErrorStats e = Cmp(t, test);
  EXPECT_EQ(e.InteriorPixels, interior);
  EXPECT_EQ(e.SilhouettePixels, silhouette);
  EXPECT_NEAR(e.InteriorRMSE, d * std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_NEAR(e.InteriorMax, d, 1e-15);
  EXPECT_EQ(e.SilhouetteRMSE, 0.0);
  EXPECT_EQ(e.SilhouetteMax, 0.0);
  EXPECT_NEAR(e.RMSE,
    d * std::sqrt(2.0 / 3.0) * std::sqrt(double(interior) / double(interior + silhouette)), 1e-15);
  EXPECT_NEAR(e.Max, d, 1e-15);
}

// Coverage errors: K truth pixels missing in the test (background 0 instead of c) and J extra
// pixels of colour q outside: silhouette RMSE = sqrt((K c^2 + J q^2) / N_sil) per channel.
TEST(StudyMetrics, CoveragePerturbationGivesExactRMSE)
{
  const Img t = Disc(64, 64, 32.0, 32.0, 20.0, 0.75);
  Img test = t;
  // Remove the rightmost covered pixel of rows 20..29 and add one pixel left of each of rows
  // 30..34 (all on the silhouette).
  long missing = 0, extra = 0;
  for (int j = 20; j < 30; ++j)
  {
    for (int i = 63; i >= 0; --i)
    {
      const int p = j * 64 + i;
      if (t.Cov[p])
      {
        test.Cov[p] = 0;
        test.RGB[3 * p] = test.RGB[3 * p + 1] = test.RGB[3 * p + 2] = 0.0;
        ++missing;
        break;
      }
    }
  }
  const double q = 0.25;
  for (int j = 30; j < 35; ++j)
  {
    for (int i = 0; i < 64; ++i)
    {
      const int p = j * 64 + i;
      if (t.Cov[p])
      {
        test.Cov[p - 1] = 1;
        test.RGB[3 * (p - 1)] = test.RGB[3 * (p - 1) + 1] = test.RGB[3 * (p - 1) + 2] = q;
        ++extra;
        break;
      }
    }
  }
  ASSERT_EQ(missing, 10);
  ASSERT_EQ(extra, 5);
  const ErrorStats e = Cmp(t, test);
  const ErrorStats same = Cmp(t, t);
  // The extra pixels were already in the band (1 px outside the truth's edge).
  EXPECT_EQ(e.SilhouettePixels, same.SilhouettePixels);
  EXPECT_EQ(e.InteriorRMSE, 0.0);
  const double expected = std::sqrt((missing * 0.75 * 0.75 + extra * q * q) / e.SilhouettePixels);
  EXPECT_NEAR(e.SilhouetteRMSE, expected, 1e-15);
  EXPECT_NEAR(e.SilhouetteMax, 0.75, 1e-15);
  EXPECT_NEAR(e.RMSE,
    std::sqrt((missing * 0.75 * 0.75 + extra * q * q) / (e.SilhouettePixels + e.InteriorPixels)),
    1e-15);
}

// A coverage error far from the truth's silhouette (a spurious blob) is silhouette error too.
TEST(StudyMetrics, SpuriousCoverageCountsAsSilhouette)
{
  const Img t = Disc(64, 64, 20.0, 20.0, 10.0, 0.5);
  Img test = t;
  const int p = 50 * 64 + 50;
  test.Cov[p] = 1;
  test.RGB[3 * p] = 1.0;
  const ErrorStats e = Cmp(t, test);
  const ErrorStats same = Cmp(t, t);
  EXPECT_EQ(e.SilhouettePixels, same.SilhouettePixels + 1);
  EXPECT_NEAR(e.SilhouetteMax, 1.0, 1e-15);
  EXPECT_NEAR(e.SilhouetteRMSE, std::sqrt(1.0 / (3.0 * e.SilhouettePixels)), 1e-15);
}

// The truth image of a lit sphere rounded to 8 bits: the interior RMSE is the quantisation
// floor 1 / (255 sqrt 12) within a few percent, and no coverage changes.
TEST(StudyMetrics, EightBitFloor)
{
  Scene sc;
  Shape ball;
  sc.Objects.push_back({ ball, Material() });
  Light l;
  l.Position = V3(0.5, 0.5, 4.5); // near the eye: every visible pixel is lit, none saturates
  l.DiffuseI = l.SpecularI = V3(10, 10, 10);
  sc.Lights.push_back(l);
  Camera cam;
  cam.Position = V3(0, 0, 4.5);
  const TruthImage t = RenderTruth(sc, cam, 200, 200);
  std::vector<double> q(t.RGB.size());
  for (size_t k = 0; k < q.size(); ++k)
  {
    q[k] = std::round(t.RGB[k] * 255.0) / 255.0;
  }
  const ErrorStats e = CompareImages(200, 200, t.RGB, t.Coverage, q, t.Coverage);
  EXPECT_GT(e.InteriorPixels, 15000);
  EXPECT_NEAR(e.InteriorRMSE / QuantisationFloor(), 1.0, 0.05);
  EXPECT_LE(e.Max, 0.5 / 255.0 + 1e-12);
}

// The same known perturbations on a float image (what the study's float32 read-back gives):
// a perturbation far below the 8-bit floor is measured exactly, and rounding the truth to float
// leaves an RMSE at the float32 floor, thousands of times below the 8-bit one.
TEST(StudyMetrics, FloatImagesKeepSubEightBitErrors)
{
  const Img t = Disc(96, 80, 48.0, 40.0, 30.0, 0.5);
  const std::vector<unsigned char> band = SilhouetteMask(t.W, t.H, t.Cov, t.Cov);
  const double d = std::ldexp(1.0, -14); // 6.1e-5, a sixtieth of 1/255, exact in float
  Img test = t;
  for (int p = 0; p < t.W * t.H; ++p)
  {
    if (!band[p] && t.Cov[p])
    {
      test.RGB[3 * p + 2] = static_cast<float>(t.RGB[3 * p + 2] + d); // as a float read-back
    }
  }
  const ErrorStats e = Cmp(t, test);
  EXPECT_NEAR(e.InteriorRMSE, d / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(e.InteriorMax, d, 1e-15);
  EXPECT_EQ(e.SilhouetteRMSE, 0.0);
  EXPECT_LT(e.InteriorRMSE, QuantisationFloor() / 10.0);

  // A smooth image in (0, 1) rounded to float: the error is below half a float spacing per value
  // and the RMSE within the float32 floor.
  Img smooth = t;
  for (size_t k = 0; k < smooth.RGB.size(); ++k)
  {
    smooth.RGB[k] = smooth.Cov[k / 3] ? 0.5 + 0.4 * std::sin(0.01 * double(k)) : 0.0;
  }
  Img rounded = smooth;
  for (double& v : rounded.RGB)
  {
    v = static_cast<float>(v);
  }
  const ErrorStats f = Cmp(smooth, rounded);
  EXPECT_GT(f.InteriorRMSE, 0.0);
  EXPECT_LE(f.Max, std::ldexp(1.0, -25));
  EXPECT_LE(f.RMSE, 1.5 * ReadbackFloor("float32"));
  EXPECT_LT(ReadbackFloor("float32"), QuantisationFloor() / 1000.0);
  EXPECT_DOUBLE_EQ(ReadbackFloor("uint8"), QuantisationFloor());
  EXPECT_EQ(ReadbackFloor("none"), 0.0);
}
