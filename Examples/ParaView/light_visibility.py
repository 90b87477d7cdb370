"""Light as data across pieces: the bunny split by RedistributeDataSet, then ExtractSurface, then
LightVisibility (a point light and a directional light, at the cell centroids) with or without
the exchange of occluders between ranks. Each cell's LightVisibility and Irradiance are compared
with those of the whole mesh (the same filter on the undistributed reader output); the cells are
matched by their centroids.

  mpirun -np 2 build/paraview/bin/vtkshading-pvbatch Examples/ParaView/light_visibility.py \\
      Testing/Data/bunny.ply [exchange|noexchange]

Prints `vtkshading-light-visibility ranks=... exchange=... cells=... differing_cells=...
lit_cells=... max_irradiance_difference=... seconds=... rank0_bytes_sent=...
rank0_bytes_received=... exchanges=...`, then the check line `vtkshading-check: ok` when, with
the exchange, no cell differs from the serial result (and many are lit, many not), and without it, at
more than one rank, some cell does (the shadows the exchange carries across pieces).
"""
import re
import sys
import time

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F403
from paraview.vtk.numpy_interface import dataset_adapter as dsa

import numpy as np

LoadDistributedPlugin('vtkShading', ns=globals())  # noqa: F405

mesh = sys.argv[1]
exchange = (sys.argv[2] if len(sys.argv) > 2 else 'exchange') == 'exchange'

reader = PLYReader(FileNames=[mesh])
pieces = ExtractSurface(Input=RedistributeDataSet(Input=reader))
# A low point light beside the ears and a grazing directional light: the head and the ears
# shadow the back and the body across the pieces' boundaries.
lighting = dict(PointLights=[0.12, 0.2, 0.02, 0.004], DirectionalLights=[-1.0, 0.35, -0.2, 1.0],
                Association='Cells')


def by_centroid(data):
    """The cells' arrays keyed by their centroids (the bunny's cells are triangles)."""
    d = dsa.WrapDataObject(data)
    polys = np.asarray(d.Polygons).reshape(-1, 4)
    if polys.size and not np.all(polys[:, 0] == 3):
        raise RuntimeError('expected triangles')
    points = np.asarray(d.Points, dtype=np.float64)
    centroids = points[polys[:, 1:]].mean(axis=1)
    visibility = np.asarray(d.CellData['LightVisibility'])
    irradiance = np.asarray(d.CellData['Irradiance'])
    return {tuple(c): (visibility[i], irradiance[i]) for i, c in enumerate(centroids)}


serial = by_centroid(sm.Fetch(LightVisibility(Input=reader, **lighting)))  # noqa: F405
distributed = LightVisibility(Input=pieces, ExchangeOccluders=int(exchange), **lighting)  # noqa
start = time.perf_counter()
distributed.UpdatePipeline()
seconds = time.perf_counter() - start
parallel = by_centroid(sm.Fetch(distributed))
state = str(distributed.GetClientSideObject())


def field(name):
    m = re.search(r'\b%s: (\d+)' % name, state)
    return int(m.group(1)) if m else -1


if set(parallel) != set(serial):
    raise RuntimeError('the pieces do not hold the serial cells (%d against %d)'
                       % (len(parallel), len(serial)))
differing = 0
worst = 0.0
lit = 0
for c, (vis, irr) in serial.items():
    pvis, pirr = parallel[c]
    differing += int(not np.array_equal(vis, pvis))
    worst = max(worst, abs(float(irr) - float(pirr)))
    lit += int(np.any(vis == 1))
ranks = sm.ActiveConnection.GetNumberOfDataPartitions()
print('vtkshading-light-visibility ranks=%d exchange=%d cells=%d differing_cells=%d'
      ' lit_cells=%d max_irradiance_difference=%.3g seconds=%.4f rank0_bytes_sent=%d'
      ' rank0_bytes_received=%d exchanges=%d'
      % (ranks, exchange, len(serial), differing, lit, worst, seconds,
         field('ExchangeBytesSent'), field('ExchangeBytesReceived'), field('NumberOfExchanges')))
if exchange:
    ok = differing == 0 and worst == 0.0 and 100 < lit < len(serial) - 100
else:
    ok = ranks < 2 or differing > 0
print('vtkshading-check: %s' % ('ok' if ok else 'FAILED'))
