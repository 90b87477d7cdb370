"""Vertex normals across pieces: the bunny split by RedistributeDataSet, then ExtractSurface, then
(or not) GhostCellsGenerator, then VertexNormals at each weighting. The owned points' normals are
compared with the normals of the whole mesh (the same filter on the undistributed reader output),
and the view renders the normals-colored bunny.

  mpirun -np 3 build/paraview/bin/vtkshading-pvbatch Examples/ParaView/normals_ghosts.py \
      Testing/Data/bunny.ply out.png [ghosts|noghosts]

Prints one line per weighting: vtkshading-normals weighting=... ghosts=... max_error_degrees=...
owned_points=... (the owned points found in the serial mesh by their coordinates), then the check
line `vtkshading-check: ok` when, with ghosts, every weighting is within 1e-5 degrees of the
serial normals, and without ghosts, at more than one rank, some normal is more than 1 degree off
(the seams the ghosts remove).
"""
import math
import sys

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F403
from paraview.vtk.numpy_interface import dataset_adapter as dsa

import numpy as np

LoadDistributedPlugin('vtkShading', ns=globals())  # noqa: F405

mesh, out = sys.argv[1], sys.argv[2]
use_ghosts = (sys.argv[3] if len(sys.argv) > 3 else 'ghosts') == 'ghosts'

reader = PLYReader(FileNames=[mesh])
pieces = ExtractSurface(Input=RedistributeDataSet(Input=reader))
split = GhostCellsGenerator(Input=pieces) if use_ghosts else pieces


def angles_degrees(a, b):
    """Angle between rows of a and b, robust near 0 (atan2 of |a x b| and a . b)."""
    a = a.astype(np.float64)
    b = b.astype(np.float64)
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.sum(a * b, axis=1)))


worst = {}
for weighting in ['Uniform', 'Area', 'Angle', 'Max']:
    serial = dsa.WrapDataObject(sm.Fetch(VertexNormals(Input=reader, Weighting=weighting)))
    index = {tuple(p): i for i, p in enumerate(np.asarray(serial.Points))}
    parallel = dsa.WrapDataObject(sm.Fetch(VertexNormals(Input=split, Weighting=weighting)))
    points = np.asarray(parallel.Points)
    normals = np.asarray(parallel.PointData['Normals'])
    if 'vtkGhostType' in parallel.PointData.keys():
        owned = np.asarray(parallel.PointData['vtkGhostType']) == 0
    else:
        owned = np.ones(len(points), bool)
    rows = [index.get(tuple(p), -1) for p in points[owned]]
    if min(rows, default=-1) < 0:
        raise RuntimeError('an owned point is not in the serial mesh')
    err = angles_degrees(normals[owned], np.asarray(serial.PointData['Normals'])[rows])
    worst[weighting] = float(err.max())
    print('vtkshading-normals weighting=%s ghosts=%d max_error_degrees=%.3g owned_points=%d'
          ' serial_points=%d' % (weighting, use_ghosts, worst[weighting], len(rows),
                                 serial.GetNumberOfPoints()))

ranks = sm.ActiveConnection.GetNumberOfDataPartitions()
if use_ghosts:
    ok = max(worst.values()) <= 1e-5
else:
    ok = ranks < 2 or min(worst.values()) > 1.0
print('vtkshading-check: %s (ranks=%d ghosts=%d worst=%.3g degrees)'
      % ('ok' if ok else 'FAILED', ranks, use_ghosts, max(worst.values())))

view = CreateView('BlinnPhongRenderView')
view.ViewSize = [300, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.2, 0.2, 0.25]
view.ShadingFrequency = 'Vertex'
display = Show(VertexNormals(Input=split, Weighting='Max'), view)
display.ColorArrayName = ['POINTS', '']
view.CameraPosition = [-0.02, 0.12, 0.45]
view.CameraFocalPoint = [-0.02, 0.11, 0.0]
view.CameraViewUp = [0, 1, 0]
Render(view)
SaveScreenshot(out, view, ImageResolution=[300, 300])
