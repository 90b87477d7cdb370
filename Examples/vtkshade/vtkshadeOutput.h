// SPDX-License-Identifier: BSD-3-Clause
// vtkshade's rendering and output: the GPU pass in a window when an X display opens (not with
// --cpu), otherwise the CPU reference renderer; then the PNG, the summary and timing lines, and
// the --interactive window.
#ifndef vtkshadeOutput_h
#define vtkshadeOutput_h

#include "vtkshadeArguments.h"

#include "vtkBlinnPhongPass.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"

class vtkRenderer;

namespace vtkshade
{
class CapturingOutputWindow;
struct Scene;

/// The seconds each step took, for the "time:" line.
struct Timings
{
  double Load = 0.0;
  double Normals = 0.0;
  double Render = 0.0;
};

/// One run's renderer and image. Holds the X connection (see vtkShadingDisplay.h) until the
/// window is gone.
class Output
{
public:
  /// Picks the renderer: opens the display unless --cpu, and prints a "note:" line when it falls
  /// back to the CPU (unless --quiet). Fails for --interactive with neither a display nor -o.
  Output(const Options& o, CapturingOutputWindow* log);

  /// Renders the scene into the image (read back from the window with the GPU pass and -o).
  void Render(vtkRenderer* renderer);

  /// Writes -o (if given), prints the summary lines (unless --quiet), runs the --interactive
  /// window, then releases the pass's graphics resources.
  void Finish(const Scene& scene, const Timings& timings);

private:
  void RenderGPU(vtkRenderer* renderer);
  void RenderCPU(vtkRenderer* renderer);
  void PrintSummary(const Scene& scene, const Timings& timings) const;
  void Interact();

  struct DisplayConnection
  {
    void* Display = nullptr;
    ~DisplayConnection();
  };
  DisplayConnection Connection; // first member: closed after the window is destroyed
  const Options& O;
  CapturingOutputWindow* Log;
  vtkNew<vtkImageData> Image;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkBlinnPhongPass> Pass;
  const char* Engine = "gpu";
};

} // namespace vtkshade

#endif
