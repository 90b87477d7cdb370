"""The four normal weightings on a coarse, irregular sphere, Phong-shaded side by side.

source -> vtkVertexNormals (Uniform, Area, Angle, Max) -> mapper -> renderers with
vtkBlinnPhongPass (Fragment). Usage: weighting_sphere.py OUT.png [BASELINE.png]
"""
import math
import sys

import vtkshading
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersModeling import vtkLinearSubdivisionFilter
from vtkmodules.vtkFiltersSources import vtkCubeSource

import vtkshading_examples as ex

display = ex.hold_display()
# A "cube sphere": a subdivided cube pushed onto the unit sphere. Its triangles vary in size and
# shape, so the weightings give visibly different normals.
cube = vtkCubeSource()
triangles = vtkTriangleFilter()
triangles.SetInputConnection(cube.GetOutputPort())
clean = vtkCleanPolyData()
clean.SetInputConnection(triangles.GetOutputPort())
subdivide = vtkLinearSubdivisionFilter()
subdivide.SetInputConnection(clean.GetOutputPort())
subdivide.SetNumberOfSubdivisions(2)
subdivide.Update()
mesh = subdivide.GetOutput()
points = mesh.GetPoints()
for i in range(points.GetNumberOfPoints()):
    x, y, z = points.GetPoint(i)
    r = math.sqrt(x * x + y * y + z * z)
    points.SetPoint(i, x / r, y / r, z / r)

window = ex.offscreen_window(640, 180)
for column, weighting in enumerate(("Uniform", "Area", "Angle", "Max")):
    normals = vtkshading.vtkVertexNormals()
    normals.SetInputData(mesh)
    getattr(normals, "SetWeightingTo" + weighting)()
    renderer = ex.add_view(window, (column / 4.0, 0.0, (column + 1) / 4.0, 1.0),
                           normals.GetOutputPort(), (0.4, 0.6, 0.9), (1.5, 2.0, 3.0), 14.0,
                           0.2, "Fragment")
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(0.4, 0.3, 4.2)
    renderer.ResetCameraClippingRange()
window.Render()
sys.exit(ex.save_and_check(window, sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None))
