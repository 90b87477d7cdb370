// SPDX-License-Identifier: BSD-3-Clause
// Test helper of vtkshade: checks that a PNG exists, has the expected size and shows a shaded
// object (many distinct colours, a fair share of pixels that differ from the background).
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"

#include <cstdlib>
#include <iostream>
#include <set>

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: vtkshade-checkpng FILE.png WIDTH HEIGHT\n";
    return 2;
  }
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(argv[1]))
  {
    std::cerr << "checkpng: '" << argv[1] << "' is not a readable PNG\n";
    return 1;
  }
  reader->SetFileName(argv[1]);
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  const int w = std::atoi(argv[2]), h = std::atoi(argv[3]);
  if (dims[0] != w || dims[1] != h)
  {
    std::cerr << "checkpng: size " << dims[0] << "x" << dims[1] << ", expected " << w << "x" << h
              << "\n";
    return 1;
  }
  const int nc = img->GetNumberOfScalarComponents();
  if (img->GetScalarType() != VTK_UNSIGNED_CHAR || nc < 3)
  {
    std::cerr << "checkpng: not an 8-bit RGB image\n";
    return 1;
  }
  const auto* px = static_cast<const unsigned char*>(img->GetScalarPointer());
  const long n = static_cast<long>(w) * h;
  const unsigned char* bg = px; // the bottom-left corner is background
  long object = 0;
  std::set<int> colours;
  for (long i = 0; i < n; ++i)
  {
    const unsigned char* p = px + nc * i;
    if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 6)
    {
      ++object;
    }
    colours.insert((p[0] << 16) | (p[1] << 8) | p[2]);
  }
  const double fraction = static_cast<double>(object) / n;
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
  return 0;
}
