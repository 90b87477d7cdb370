"""The seed's falloff scene: a point light near a large plane, a box casting a shadow.

Brightness falls as 1/r^2 away from the light. vtkBlinnPhongPass renders it with shadows
(renderer.SetUseShadows(True), VTK's convention) from Embree occlusion rays evaluated per
fragment, and reports what it simulated (add shading.SetAmbientOcclusionSamples(n) for AO). The CPU reference
renderer (vtkShadingReferenceRenderer, no display needed) renders the same scene for comparison.
Usage: falloff_shadows.py OUT.png [BASELINE.png]
"""
import sys

import vtkshading
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkPlaneSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer,
                                         vtkWindowToImageFilter)
from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass

import vtkshading_examples as ex

display = ex.hold_display()
renderer = vtkRenderer()
renderer.SetBackground(0.0, 0.0, 0.0)
renderer.SetUseShadows(True)
renderer.SetAmbient(0.15, 0.15, 0.15)
for source in (vtkPlaneSource(), vtkCubeSource()):
    if isinstance(source, vtkPlaneSource):
        source.SetOrigin(-6, -6, 0)
        source.SetPoint1(6, -6, 0)
        source.SetPoint2(-6, 6, 0)
        source.SetResolution(24, 24)
    else:
        source.SetBounds(-0.5, 0.5, 0.8, 1.8, 0.0, 1.0)
    normals = vtkshading.vtkVertexNormals()
    normals.SetInputConnection(source.GetOutputPort())
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(normals.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetAmbient(1.0)
    actor.GetProperty().SetDiffuse(0.9)
    renderer.AddActor(actor)
light = vtkLight()
light.SetLightTypeToSceneLight()
light.SetPositional(True)
light.SetConeAngle(180)
light.SetPosition(0.0, -0.5, 1.2)
light.SetIntensity(0.8)
renderer.AddLight(light)
camera = renderer.GetActiveCamera()
camera.SetPosition(0, -9, 7)
camera.SetFocalPoint(0, 0.5, 0)
camera.SetViewUp(0, 0, 1)

shading = vtkshading.vtkBlinnPhongPass()
shading.SetDelegatePass(vtkRenderStepsPass())
shading.SetFrequencyToFragment()
renderer.SetPass(shading)
window = ex.offscreen_window(400, 300)
window.AddRenderer(renderer)
window.Render()
print("shader variant: %s" % shading.GetShaderVariantKey())
print("rays: %d (%d primary, %d shadow, %d AO), BVH builds: %d" % (
    shading.GetNumberOfRaysLastFrame(), shading.GetNumberOfPrimaryRaysLastFrame(),
    shading.GetNumberOfShadowRaysLastFrame(), shading.GetNumberOfAmbientOcclusionRaysLastFrame(),
    shading.GetNumberOfBVHBuilds()))
grab = vtkWindowToImageFilter()
grab.SetInput(window)
grab.ReadFrontBufferOff()
ex.write_png(grab, sys.argv[1])
print("wrote", sys.argv[1])

# The same scene on the CPU (double precision): the GPU image should match it.
reference = vtkshading.vtkShadingReferenceRenderer()
reference.SetFrequencyToFragment()
image = vtkImageData()
if not reference.Render(renderer, 400, 300, image):
    sys.exit(1)
grab.Update()
gpu = grab.GetOutput().GetPointData().GetScalars()
cpu = image.GetPointData().GetScalars()
worst = max(abs(gpu.GetComponent(i, k) - cpu.GetComponent(i, k))
            for i in range(0, gpu.GetNumberOfTuples(), 7) for k in range(3))
print("GPU against the CPU reference (every 7th pixel): max difference %d/255" % worst)
sys.exit(ex.check_baseline(sys.argv[1], sys.argv[2]) if len(sys.argv) > 2 else 0)
