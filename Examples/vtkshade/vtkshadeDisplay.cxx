// SPDX-License-Identifier: BSD-3-Clause
// The X connection of vtkshade, also used by the rendering tests and benchmarks (kept apart:
// Xlib's macros clash with VTK's headers).
#include <X11/Xlib.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace vtkshade
{

// Opens the display named by $DISPLAY, or returns nullptr when there is none. Xvfb resets itself
// when its last client disconnects and refuses connections meanwhile, so a set $DISPLAY is
// retried for about five seconds. The connection is held while the tool renders, so the server
// cannot reset under the render window.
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
