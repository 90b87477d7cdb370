"""Small helpers shared by the example scripts: display handling and baseline comparison."""
import ctypes
import ctypes.util
import os
import sys
import time

from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass

import vtkshading


def hold_display():
    """Opens (and keeps) an X connection once the server accepts one.

    Xvfb resets when its last client disconnects; a window opened during the reset fails. Holding
    a connection for the life of the script avoids that race (rendering needs a display here).
    """
    name = ctypes.util.find_library("X11")
    if not name or not os.environ.get("DISPLAY"):
        return None
    x11 = ctypes.CDLL(name)
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    for _ in range(100):
        display = x11.XOpenDisplay(None)
        if display:
            return display
        time.sleep(0.05)
    return None


def add_view(window, viewport, port, colour, light_position, intensity, ambient, frequency):
    """A renderer in `viewport` of `window` showing `port`'s mesh, lit by one point light and
    shaded by vtkBlinnPhongPass at `frequency` ("Face", "Vertex" or "Fragment")."""
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(port)
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetDiffuseColor(*colour)
    actor.GetProperty().SetSpecular(0.5)
    vtkshading.vtkBlinnPhongPass.SetActorSpecularPower(actor, 70.0)
    renderer = vtkRenderer()
    renderer.SetViewport(*viewport)
    renderer.SetBackground(0.1, 0.1, 0.12)
    renderer.SetAmbient(ambient, ambient, ambient)
    renderer.AutomaticLightCreationOff()
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPositional(True)
    light.SetConeAngle(180)
    light.SetPosition(*light_position)
    light.SetIntensity(intensity)
    renderer.AddLight(light)
    renderer.AddActor(actor)
    shading = vtkshading.vtkBlinnPhongPass()
    shading.SetDelegatePass(vtkRenderStepsPass())
    getattr(shading, "SetFrequencyTo" + frequency)()
    renderer.SetPass(shading)
    window.AddRenderer(renderer)
    return renderer


def offscreen_window(width, height):
    """An offscreen render window without multisampling (strict baselines need exact pixels)."""
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(width, height)
    return window


def save_and_check(window, path, baseline=None):
    """Writes the rendered window (back buffer) to `path` as PNG and, given a baseline, compares
    it strictly (check_baseline). Returns an exit code: 0 without a baseline."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    write_png(grab, path)
    print("wrote", path)
    return check_baseline(path, baseline) if baseline else 0


def write_png(image_algorithm, path):
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(image_algorithm.GetOutputPort())
    writer.Write()


def check_baseline(path, baseline):
    """Strict comparison (no shift, no averaging): every pixel within 2/255, mean within 0.2/255.

    With VTKSHADING_WRITE_BASELINES=1 the image becomes the baseline instead. Returns an exit code.
    """
    if os.environ.get("VTKSHADING_WRITE_BASELINES") == "1":
        with open(path, "rb") as src, open(baseline, "wb") as dst:
            dst.write(src.read())
        print("wrote baseline", baseline)
        return 0
    if not os.path.exists(baseline):
        print("missing baseline", baseline, file=sys.stderr)
        return 1
    images = []
    for p in (path, baseline):
        r = vtkPNGReader()
        r.SetFileName(p)
        r.Update()
        images.append(r.GetOutput())
    a, b = images
    if a.GetDimensions() != b.GetDimensions():
        print("size differs:", a.GetDimensions(), "vs", b.GetDimensions(), file=sys.stderr)
        return 1
    sa, sb = a.GetPointData().GetScalars(), b.GetPointData().GetScalars()
    worst, total, n = 0, 0, 0
    for i in range(sa.GetNumberOfTuples()):
        for k in range(3):
            d = abs(int(sa.GetComponent(i, k)) - int(sb.GetComponent(i, k)))
            worst = max(worst, d)
            total += d
            n += 1
    mean = total / n
    print("compared with %s: max %d/255, mean %.3f/255" % (os.path.basename(baseline), worst, mean))
    return 0 if worst <= 2 and mean <= 0.2 else 1
