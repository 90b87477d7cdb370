// SPDX-License-Identifier: BSD-3-Clause
// An X connection held for the whole test run (kept apart: Xlib's macros clash with VTK's).
#include <X11/Xlib.h>

#include <chrono>
#include <thread>

namespace vtkBlinnPhongTest
{

// Xvfb resets itself when its last client disconnects, and a window opened during the reset
// fails ("bad X server connection"): wait until the server accepts a connection, then hold it.
void* OpenDisplayWithRetry()
{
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

} // namespace vtkBlinnPhongTest
