"""The seed's falloff scene: a point light near a large plane, a box casting a shadow.

Brightness falls as 1/r^2 away from the light. Shadows come from Embree occlusion rays in the CPU
reference renderer (vtkShadingReferenceRenderer), which needs no display.
Usage: falloff_shadows.py OUT.png [BASELINE.png]
"""
import sys

import vtkshading
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkPlaneSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer
from vtkmodules.vtkIOImage import vtkPNGWriter

import vtkshading_examples as ex

renderer = vtkRenderer()
renderer.SetBackground(0.0, 0.0, 0.0)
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

reference = vtkshading.vtkShadingReferenceRenderer()
reference.SetFrequencyToFragment()
reference.ShadowsOn()
image = vtkImageData()
if not reference.Render(renderer, 400, 300, image):
    sys.exit(1)
print("rays: %d primary, %d shadow" % (reference.GetNumberOfPrimaryRays(),
                                        reference.GetNumberOfShadowRays()))
writer = vtkPNGWriter()
writer.SetFileName(sys.argv[1])
writer.SetInputData(image)
writer.Write()
print("wrote", sys.argv[1])
sys.exit(ex.check_baseline(sys.argv[1], sys.argv[2]) if len(sys.argv) > 2 else 0)
