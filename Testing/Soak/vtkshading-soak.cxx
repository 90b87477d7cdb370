// SPDX-License-Identifier: BSD-3-Clause
// Soak run of vtkBlinnPhongPass (issue 16): N frames (default 10,000) in one offscreen window with
// the geometry, camera, lights, frequency, shadows and AO changing between frames, then
// ReleaseGraphicsResources. It reports the resident memory (RSS) after the warm-up and at the
// end, the live GL objects (buffers, textures, vertex arrays, programs, framebuffers: the names
// the context still knows) and the live Embree devices and scenes (vtkShadingTestHooks.h) before
// and after the release, and fails (exit 1) when the RSS grew by more than --max-growth percent
// after the warm-up or when the release leaves more objects than the window had before the
// pass's first frame. Not a timing: it measures memory and object counts only.
//
// Usage: vtkshading-soak [--frames N] [--warmup W] [--max-growth PCT] [--report-every K]
// (run under xvfb-run -a).
#include "vtkShadingTestHooks.h"

#include "vtkActor.h"
#include "vtkBlinnPhongPass.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtk_glew.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace
{
namespace Hooks = vtkShadingCore::TestHooks;

double ResidentMiB()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) /
    (1024.0 * 1024.0);
}

// The GL names the current context knows, of each kind, up to id `upTo`.
struct GLObjects
{
  long Buffers = 0, Textures = 0, VertexArrays = 0, Programs = 0, Framebuffers = 0;
  long Total() const
  {
    return this->Buffers + this->Textures + this->VertexArrays + this->Programs +
      this->Framebuffers;
  }
};

GLObjects CountGLObjects(vtkOpenGLRenderWindow* window, unsigned upTo = 16384)
{
  window->MakeCurrent();
  GLObjects n;
  for (GLuint id = 1; id <= upTo; ++id)
  {
    n.Buffers += glIsBuffer(id) ? 1 : 0;
    n.Textures += glIsTexture(id) ? 1 : 0;
    n.VertexArrays += glIsVertexArray(id) ? 1 : 0;
    n.Programs += glIsProgram(id) ? 1 : 0;
    n.Framebuffers += glIsFramebuffer(id) ? 1 : 0;
  }
  return n;
}

void Print(const char* when, const GLObjects& gl)
{
  std::printf("%s: GL objects %ld (buffers %ld, textures %ld, vertex arrays %ld, programs %ld, "
              "framebuffers %ld); Embree devices %lld, scenes %lld\n",
    when, gl.Total(), gl.Buffers, gl.Textures, gl.VertexArrays, gl.Programs, gl.Framebuffers,
    Hooks::LiveEmbreeDevices().load(), Hooks::LiveEmbreeScenes().load());
}

struct Options
{
  long Frames = 10000;
  long Warmup = 200;
  double MaxGrowth = 5.0;
  long ReportEvery = 1000;
};

Options Parse(int argc, char* argv[])
{
  Options o;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    const double v = std::atof(argv[i + 1]);
    if (a == "--frames")
    {
      o.Frames = static_cast<long>(v);
    }
    else if (a == "--warmup")
    {
      o.Warmup = static_cast<long>(v);
    }
    else if (a == "--max-growth")
    {
      o.MaxGrowth = v;
    }
    else if (a == "--report-every")
    {
      o.ReportEvery = static_cast<long>(v);
    }
  }
  return o;
}

// Frame f's changes: geometry (resolution every 40 frames, position every frame), camera
// (azimuth), light (position), frequency (every 7), shadows (every 11), AO (every 13).
void Change(long f, vtkSphereSource* sphere, vtkActor* actor, vtkRenderer* ren, vtkLight* light,
  vtkBlinnPhongPass* pass)
{
  if (f % 40 == 0)
  {
    sphere->SetThetaResolution(12 + static_cast<int>((f / 40) % 5) * 6);
    sphere->SetPhiResolution(8 + static_cast<int>((f / 40) % 3) * 4);
  }
  actor->SetPosition(0.1 * ((f % 10) - 5), 0.0, 0.0);
  ren->GetActiveCamera()->Azimuth(3.0);
  light->SetPosition(2.0 + (f % 5), 3.0, 4.0 - (f % 3));
  pass->SetFrequency(static_cast<int>((f / 7) % 3));
  ren->SetUseShadows((f / 11) % 2 == 1);
  pass->SetAmbientOcclusionSamples((f / 13) % 2 == 1 ? 4 : 0);
}
}

int main(int argc, char* argv[])
{
  const Options o = Parse(argc, argv);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(96, 96);
  vtkNew<vtkRenderer> ren;
  ren->AutomaticLightCreationOff();
  window->AddRenderer(ren);
  window->Render(); // the context, before the pass and the mesh
  auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!gl)
  {
    std::fprintf(stderr, "soak: not an OpenGL render window\n");
    return 1;
  }
  const GLObjects before = CountGLObjects(gl);
  Print("before the pass", before);

  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkSphereSource> ground;
  ground->SetRadius(3.0);
  ground->SetCenter(0.0, 0.0, -3.6);
  vtkNew<vtkPolyDataMapper> mapper, groundMapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  groundMapper->SetInputConnection(ground->GetOutputPort());
  vtkNew<vtkActor> actor, groundActor;
  actor->SetMapper(mapper);
  groundActor->SetMapper(groundMapper);
  actor->GetProperty()->SetSpecular(0.4);
  ren->AddActor(actor);
  ren->AddActor(groundActor);
  ren->SetAmbient(0.3, 0.3, 0.3);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(true);
  light->SetConeAngle(180.0);
  ren->AddLight(light);
  ren->GetActiveCamera()->SetPosition(0.0, -4.0, 3.0);
  ren->ResetCamera();
  vtkNew<vtkBlinnPhongPass> pass;
  vtkNew<vtkRenderStepsPass> steps;
  pass->SetDelegatePass(steps);
  ren->SetPass(pass);

  double warm = 0.0, peak = 0.0;
  long long rays = 0;
  for (long f = 0; f < o.Frames; ++f)
  {
    Change(f, sphere, actor, ren, light, pass);
    window->Render();
    rays += pass->GetNumberOfRaysLastFrame();
    const double rss = ResidentMiB();
    peak = f >= o.Warmup ? std::max(peak, rss) : peak;
    if (f + 1 == o.Warmup)
    {
      warm = rss;
      Print("after the warm-up", CountGLObjects(gl));
      std::printf("after the warm-up (%ld frames): RSS %.1f MiB\n", o.Warmup, warm);
    }
    if (o.ReportEvery > 0 && (f + 1) % o.ReportEvery == 0)
    {
      std::printf("frame %ld: RSS %.1f MiB, BVH builds %lld, rays %lld\n", f + 1, rss,
        static_cast<long long>(pass->GetNumberOfBVHBuilds()), rays);
      std::fflush(stdout);
    }
  }
  const double end = ResidentMiB();
  Print("after the last frame", CountGLObjects(gl));
  ren->ReleaseGraphicsResources(window);
  window->ReleaseGraphicsResources(window);
  const GLObjects after = CountGLObjects(gl);
  Print("after ReleaseGraphicsResources", after);
  const double growth = warm > 0.0 ? 100.0 * (end - warm) / warm : 0.0;
  std::printf("frames %ld: RSS after warm-up %.1f MiB, at the end %.1f MiB (growth %.2f%%, "
              "peak %.1f MiB), BVH builds %lld, rays %lld\n",
    o.Frames, warm, end, growth, peak, static_cast<long long>(pass->GetNumberOfBVHBuilds()), rays);
  int rc = 0;
  if (o.Frames > o.Warmup && growth > o.MaxGrowth)
  {
    std::printf("FAIL: RSS grew by %.2f%% after the warm-up (limit %.1f%%)\n", growth, o.MaxGrowth);
    rc = 1;
  }
  if (after.Total() > before.Total())
  {
    std::printf("FAIL: %ld GL objects left after ReleaseGraphicsResources (%ld before the pass)\n",
      after.Total(), before.Total());
    rc = 1;
  }
  if (Hooks::LiveEmbreeDevices() != 0 || Hooks::LiveEmbreeScenes() != 0)
  {
    std::printf("FAIL: Embree objects left after ReleaseGraphicsResources\n");
    rc = 1;
  }
  return rc;
}
