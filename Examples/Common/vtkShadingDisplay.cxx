// SPDX-License-Identifier: BSD-3-Clause
// See vtkShadingDisplay.h. The only file of the examples and tests that includes Xlib.
#include "vtkShadingDisplay.h"

#include <X11/Xlib.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace vtkshade
{

void* OpenDisplay()
{
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name)
  {
    return nullptr;
  }
  for (int attempt = 0; attempt < 100; ++attempt)
  {
    if (Display* d = XOpenDisplay(nullptr))
    {
      return d;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return nullptr;
}

void CloseDisplay(void* display)
{
  if (display)
  {
    XCloseDisplay(static_cast<Display*>(display));
  }
}

} // namespace vtkshade
