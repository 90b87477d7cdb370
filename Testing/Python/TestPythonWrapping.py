"""The Python wrapping: vtkShading's classes work from /usr/bin/python3 as in C++."""
import math
import sys

import vtkshading
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)


sphere = vtkSphereSource()
sphere.SetRadius(1.0)
sphere.SetThetaResolution(40)
sphere.SetPhiResolution(20)
normals = vtkshading.vtkVertexNormals()
normals.SetInputConnection(sphere.GetOutputPort())
normals.SetWeightingToMax()
normals.Update()
out = normals.GetOutput()
arr = out.GetPointData().GetNormals()
check(arr is not None and arr.GetName() == "Normals", "active Normals array")
check(arr.GetNumberOfTuples() == out.GetNumberOfPoints(), "one normal per point")
worst = 0.0
for i in range(out.GetNumberOfPoints()):
    p = out.GetPoint(i)
    n = arr.GetTuple3(i)
    c = (p[1] * n[2] - p[2] * n[1], p[2] * n[0] - p[0] * n[2], p[0] * n[1] - p[1] * n[0])
    d = sum(a * b for a, b in zip(p, n))
    worst = max(worst, math.degrees(math.atan2(math.sqrt(sum(x * x for x in c)), d)))
check(worst < 0.01, "Max weights are exact on a sphere (worst %.4f deg)" % worst)
check(normals.GetWeightingAsString() == "Max", "weighting string")
check(normals.GetNumberOfFallbackNormals() == 0, "no fallbacks")

# Bad input reports an error (captured) and gives an empty output.
from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

errors = []
bad = vtkPolyData()
pts = vtkPoints()
pts.InsertNextPoint(0, 0, 0)
bad.SetPoints(pts)
f = vtkshading.vtkVertexNormals()
f.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
f.SetInputData(bad)
f.Update()
check(len(errors) == 1, "one error for a mesh without faces (got %d)" % len(errors))
check(f.GetOutput().GetNumberOfPoints() == 0, "empty output on bad input")

# The render pass and the CPU reference renderer are usable too.
p = vtkshading.vtkBlinnPhongPass()
p.SetFrequencyToVertex()
check(p.GetFrequencyAsString() == "Vertex", "pass frequency")
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(normals.GetOutputPort())
actor = vtkActor()
actor.SetMapper(mapper)
ren = vtkRenderer()
ren.AddActor(actor)
light = vtkLight()
light.SetLightTypeToHeadlight()
ren.AddLight(light)
ren.GetActiveCamera().SetPosition(0, 0, 5)
ren.GetActiveCamera().SetFocalPoint(0, 0, 0)
ref = vtkshading.vtkShadingReferenceRenderer()
ref.SetFrequencyToFragment()
img = vtkImageData()
check(ref.Render(ren, 64, 48, img), "reference render")
check(img.GetDimensions() == (64, 48, 1), "image size")
centre = img.GetScalarComponentAsDouble(32, 24, 0, 0)
corner = img.GetScalarComponentAsDouble(0, 0, 0, 0)
check(centre > 100 and corner == 0, "lit sphere on black (centre %g, corner %g)" % (centre, corner))

# Light as data: a sphere lit from +z by a directional light, as point arrays.
vis = vtkshading.vtkLightVisibility()
vis.SetInputConnection(normals.GetOutputPort())
sun = vtkLight()
sun.SetPositional(False)
sun.SetPosition(0, 0, 10)
sun.SetFocalPoint(0, 0, 0)
sun.SetIntensity(2.0)
vis.AddLight(sun)
vis.SetAmbientOcclusionSamples(4)
vis.Update()
out = vis.GetOutput().GetPointData()
irr = out.GetArray("Irradiance")
check(irr is not None and out.GetArray("LightVisibility").GetNumberOfComponents() == 1
      and out.GetArray("AmbientOcclusion") is not None, "light visibility arrays")
top = max(range(irr.GetNumberOfTuples()), key=lambda i: vis.GetOutput().GetPoint(i)[2])
bottom = min(range(irr.GetNumberOfTuples()), key=lambda i: vis.GetOutput().GetPoint(i)[2])
check(abs(irr.GetValue(top) - 2.0) < 1e-3 and irr.GetValue(bottom) == 0.0,
      "irradiance 2 at the top, 0 at the bottom (%g, %g)" % (irr.GetValue(top), irr.GetValue(bottom)))
check(vis.GetNumberOfRaysLastExecute() > 0, "rays counted")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("python wrapping: all checks passed")
