// SPDX-License-Identifier: BSD-3-Clause
// Test helper of vtkshade: checks that a PNG exists, has the expected size and shows a shaded
// object (many distinct colours, a fair share of pixels that differ from the background: the
// top-left corner's colour, since the ground of --ground may reach the bottom corners).
//
// vtkshade-checkpng FILE.png WIDTH HEIGHT [--more-object-than OTHER.png PCT]
//   [--darker-than OTHER.png PCT]
// compares with another image of the same size: the object must cover at least PCT percentage
// points more of the image than in OTHER (--ground adds the ground), or at least PCT% of the
// pixels must be darker than in OTHER (a shadow on the ground).
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"

#include <cstdlib>
#include <iostream>
#include <set>
#include <string>

namespace
{

// An 8-bit RGB(A) image, bottom row first; false (with a message) when it is not one of size
// w x h.
bool ReadImage(const char* path, int w, int h, vtkImageData* img)
{
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path))
  {
    std::cerr << "checkpng: '" << path << "' is not a readable PNG\n";
    return false;
  }
  reader->SetFileName(path);
  reader->Update();
  img->DeepCopy(reader->GetOutput());
  int dims[3];
  img->GetDimensions(dims);
  if (dims[0] != w || dims[1] != h)
  {
    std::cerr << "checkpng: '" << path << "' is " << dims[0] << "x" << dims[1] << ", expected " << w
              << "x" << h << "\n";
    return false;
  }
  if (img->GetScalarType() != VTK_UNSIGNED_CHAR || img->GetNumberOfScalarComponents() < 3)
  {
    std::cerr << "checkpng: '" << path << "' is not an 8-bit RGB image\n";
    return false;
  }
  return true;
}

const unsigned char* Pixel(vtkImageData* img, long i)
{
  return static_cast<const unsigned char*>(img->GetScalarPointer()) +
    img->GetNumberOfScalarComponents() * i;
}

int Difference(const unsigned char* p, const unsigned char* q)
{
  return std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]);
}

// The fraction of the pixels that differ from the background (the top-left corner).
double ObjectFraction(vtkImageData* img, long n, long w, std::set<int>* colours)
{
  const unsigned char* bg = Pixel(img, n - w);
  long object = 0;
  for (long i = 0; i < n; ++i)
  {
    const unsigned char* p = Pixel(img, i);
    object += Difference(p, bg) > 6 ? 1 : 0;
    if (colours)
    {
      colours->insert((p[0] << 16) | (p[1] << 8) | p[2]);
    }
  }
  return static_cast<double>(object) / n;
}

// The fraction of the pixels darker in img than in other (channel sums lower by more than 12).
double DarkerFraction(vtkImageData* img, vtkImageData* other, long n)
{
  long darker = 0;
  for (long i = 0; i < n; ++i)
  {
    const unsigned char *p = Pixel(img, i), *q = Pixel(other, i);
    darker += (q[0] + q[1] + q[2]) - (p[0] + p[1] + p[2]) > 12 ? 1 : 0;
  }
  return static_cast<double>(darker) / n;
}

// One --more-object-than or --darker-than comparison; false when it fails.
bool Compare(const std::string& how, vtkImageData* img, const char* path, double pct, int w, int h)
{
  vtkNew<vtkImageData> other;
  if (!ReadImage(path, w, h, other))
  {
    return false;
  }
  const long n = static_cast<long>(w) * h;
  if (how == "--more-object-than")
  {
    const double mine = 100.0 * ObjectFraction(img, n, w, nullptr);
    const double theirs = 100.0 * ObjectFraction(other, n, w, nullptr);
    std::cout << "checkpng: object " << mine << "% here, " << theirs << "% in '" << path << "'\n";
    if (mine < theirs + pct)
    {
      std::cerr << "checkpng: the object covers " << mine << "%, not " << pct
                << " points more than the " << theirs << "% of '" << path << "'\n";
      return false;
    }
    return true;
  }
  const double darker = 100.0 * DarkerFraction(img, other, n);
  std::cout << "checkpng: " << darker << "% of the pixels darker than in '" << path << "'\n";
  if (darker < pct)
  {
    std::cerr << "checkpng: only " << darker << "% of the pixels are darker than in '" << path
              << "' (expected " << pct << "%)\n";
    return false;
  }
  return true;
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 4 || (argc - 4) % 3 != 0)
  {
    std::cerr << "usage: vtkshade-checkpng FILE.png WIDTH HEIGHT [--more-object-than OTHER.png "
                 "PCT] [--darker-than OTHER.png PCT]\n";
    return 2;
  }
  const int w = std::atoi(argv[2]), h = std::atoi(argv[3]);
  vtkNew<vtkImageData> img;
  if (w <= 0 || h <= 0 || !ReadImage(argv[1], w, h, img))
  {
    return 1;
  }
  const long n = static_cast<long>(w) * h;
  std::set<int> colours;
  const double fraction = ObjectFraction(img, n, w, &colours);
  std::cout << "checkpng: " << w << "x" << h << ", object covers " << 100.0 * fraction << "%, "
            << colours.size() << " distinct colours\n";
  if (fraction < 0.05 || fraction > 0.95)
  {
    std::cerr << "checkpng: the object covers " << 100.0 * fraction
              << "% of the image (expected 5% to 95%)\n";
    return 1;
  }
  if (colours.size() < 32)
  {
    std::cerr << "checkpng: only " << colours.size() << " distinct colours (not shaded)\n";
    return 1;
  }
  for (int a = 4; a + 2 < argc; a += 3)
  {
    const std::string how = argv[a];
    if (how != "--more-object-than" && how != "--darker-than")
    {
      std::cerr << "checkpng: unknown option '" << how << "'\n";
      return 2;
    }
    if (!Compare(how, img, argv[a + 1], std::atof(argv[a + 2]), w, h))
    {
      return 1;
    }
  }
  return 0;
}
