// SPDX-License-Identifier: BSD-3-Clause
// The X display connection that vtkshade, the study, the rendering tests and the pass benchmark
// hold while they render.
//
// Xvfb (what `xvfb-run -a` starts) resets itself when its last client disconnects and refuses
// connections while it does, so a program that opens and closes render windows one after the
// other can find the server gone between two of them. Holding one connection of its own for the
// whole run keeps the server up:
//
//   void* display = vtkshade::OpenDisplay(); // nullptr: no display, render on the CPU
//   ... render windows come and go ...
//   vtkshade::CloseDisplay(display);
//
// The connection is a void* so that this header does not include Xlib, whose macros (Bool,
// Status, None, ...) clash with VTK's headers: only vtkShadingDisplay.cxx includes it.
#ifndef vtkShadingDisplay_h
#define vtkShadingDisplay_h

namespace vtkshade
{

/// Opens the display named by $DISPLAY and returns the connection (an Xlib Display*), or nullptr
/// when $DISPLAY is unset or empty, or no server answers. A set $DISPLAY is retried for about five
/// seconds (100 tries, 50 ms apart), as Xvfb refuses connections while it resets.
void* OpenDisplay();

/// Closes a connection from OpenDisplay(); nullptr is ignored.
void CloseDisplay(void* display);

} // namespace vtkshade

#endif
