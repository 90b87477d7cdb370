"""The bunny at the three shading frequencies, side by side (a ParaView-style pipeline).

reader -> vtkVertexNormals -> mapper -> three renderers with vtkBlinnPhongPass (Face, Vertex,
Fragment). Usage: frequencies_bunny.py BUNNY.ply OUT.png [BASELINE.png]
"""
import sys

import vtkshading
from vtkmodules.vtkIOPLY import vtkPLYReader

import vtkshading_examples as ex

display = ex.hold_display()
reader = vtkPLYReader()
reader.SetFileName(sys.argv[1])
normals = vtkshading.vtkVertexNormals()
normals.SetInputConnection(reader.GetOutputPort())
normals.SetWeightingToAngle()
normals.Update()
bounds = normals.GetOutput().GetBounds()
center = [0.5 * (bounds[2 * i] + bounds[2 * i + 1]) for i in range(3)]
size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])

window = ex.offscreen_window(600, 220)
for column, frequency in enumerate(("Face", "Vertex", "Fragment")):
    renderer = ex.add_view(window, (column / 3.0, 0.0, (column + 1) / 3.0, 1.0),
                           normals.GetOutputPort(), (0.85, 0.6, 0.4),
                           (center[0] + size, center[1] + size, center[2] + 2 * size),
                           5.0 * size * size, 0.3, frequency)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(center)
    camera.SetPosition(center[0], center[1], center[2] + 2.6 * size)
    renderer.ResetCameraClippingRange()
window.Render()
sys.exit(ex.save_and_check(window, sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None))
