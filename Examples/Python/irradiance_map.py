"""Light as data: the irradiance and ambient occlusion of the bunny on a ground plane.

reader + plane -> append -> vtkVertexNormals -> vtkLightVisibility (two point lights, AO 16)
-> two views coloured by its arrays: "Irradiance" (sum of I max(0, n.l) visibility / r^2) and
"AmbientOcclusion", each with a vtkScalarBarActor. Nothing is shaded by the renderer (lighting off):
the colours are the filter's numbers. Usage: irradiance_map.py BUNNY.ply OUT.png [BASELINE.png]
"""
import sys

import vtkshading
import vtkmodules.vtkRenderingFreeType  # noqa: F401 (the scalar bars' text)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkLight,
                                         vtkPolyDataMapper, vtkRenderer)

import vtkshading_examples as ex

display = ex.hold_display()
reader = vtkPLYReader()
reader.SetFileName(sys.argv[1])
reader.Update()
lo = reader.GetOutput().GetBounds()
center = [0.5 * (lo[2 * k] + lo[2 * k + 1]) for k in range(3)]
size = max(lo[1] - lo[0], lo[3] - lo[2], lo[5] - lo[4])

# The ground under the bunny (y up, normal +y), 2.4 bunny sizes on a side.
half, y0 = 1.2 * size, lo[2]
plane = vtkPlaneSource()
plane.SetOrigin(center[0] - half, y0, center[2] + half)
plane.SetPoint1(center[0] + half, y0, center[2] + half)
plane.SetPoint2(center[0] - half, y0, center[2] - half)
plane.SetResolution(160, 160)
ground = vtkTriangleFilter()
ground.SetInputConnection(plane.GetOutputPort())
scene = vtkAppendPolyData()
scene.AddInputConnection(reader.GetOutputPort())
scene.AddInputConnection(ground.GetOutputPort())
normals = vtkshading.vtkVertexNormals()
normals.SetInputConnection(scene.GetOutputPort())

# Two unrestricted point lights (cone angle 180; vtkLight's default 30 is a spot), intensities
# in scene units squared (1/r^2 falloff). The receivers occlude themselves (no port 1).
visibility = vtkshading.vtkLightVisibility()
visibility.SetInputConnection(normals.GetOutputPort())
for offset, intensity in (((-0.8, 1.1, 0.6), 1.2), ((0.9, 0.7, -0.3), 0.5)):
    light = vtkLight()
    light.SetPositional(True)
    light.SetConeAngle(180)
    light.SetPosition(*[center[k] + size * offset[k] for k in range(3)])
    light.SetIntensity(intensity * size * size)
    visibility.AddLight(light)
visibility.SetAmbientOcclusionSamples(16)
visibility.SetAmbientOcclusionDistance(0.5 * size)
visibility.Update()
out = visibility.GetOutput()
point_data = out.GetPointData()
print("receivers: %d points, %d triangles; rays: %d; invalid points: %d" % (
    out.GetNumberOfPoints(), out.GetNumberOfPolys(), visibility.GetNumberOfRaysLastExecute(),
    visibility.GetNumberOfInvalidPointsLastExecute()))
for name in ("LightVisibility", "Irradiance", "AmbientOcclusion"):
    array = point_data.GetArray(name)
    for k in range(array.GetNumberOfComponents()):
        low, high = array.GetRange(k)
        print("%s[%d]: %.4g .. %.4g" % (name, k, low, high))


def add_view(window, viewport, array_name, value_range, stops, title):
    """A renderer in `viewport` showing the output coloured by `array_name` (colour stops
    (fraction, r, g, b) over `value_range`), unlit, with a scalar bar titled `title`."""
    colours = vtkColorTransferFunction()
    for fraction, r, g, b in stops:
        colours.AddRGBPoint(value_range[0] + fraction * (value_range[1] - value_range[0]), r, g, b)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(out)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray(array_name)
    mapper.SetLookupTable(colours)
    mapper.SetUseLookupTableScalarRange(True)
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().LightingOff()
    bar = vtkScalarBarActor()
    bar.SetLookupTable(colours)
    bar.SetTitle(title)
    bar.UnconstrainedFontSizeOn()
    bar.GetTitleTextProperty().SetFontSize(14)
    bar.GetLabelTextProperty().SetFontSize(12)
    bar.SetNumberOfLabels(5)
    bar.SetLabelFormat("%.2f")
    bar.SetPosition(0.8, 0.1)
    bar.SetWidth(0.14)
    bar.SetHeight(0.8)
    renderer = vtkRenderer()
    renderer.SetViewport(*viewport)
    renderer.SetBackground(0.1, 0.1, 0.12)
    renderer.AddActor(actor)
    renderer.AddActor2D(bar)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(center[0] + 0.1 * size, y0 + 0.25 * size, center[2])
    camera.SetPosition(center[0] + 0.5 * size, y0 + 1.9 * size, center[2] + 3.4 * size)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCameraClippingRange()
    window.AddRenderer(renderer)


window = ex.offscreen_window(760, 320)
# Irradiance from black through red to pale yellow, clipped at 1 (the key light alone gives
# 1.2 / 1.5^2, about 0.5, on the ground below it); AO from black (occluded) to white (open).
add_view(window, (0.0, 0.0, 0.5, 1.0), "Irradiance", (0.0, 1.0),
         ((0.0, 0, 0, 0), (0.35, 0.55, 0.05, 0.2), (0.7, 0.95, 0.45, 0.05), (1.0, 1.0, 1.0, 0.7)),
         "Irradiance")
add_view(window, (0.5, 0.0, 1.0, 1.0), "AmbientOcclusion", (0.0, 1.0),
         ((0.0, 0, 0, 0), (1.0, 1, 1, 1)), "AO")
window.Render()
sys.exit(ex.save_and_check(window, sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None))
