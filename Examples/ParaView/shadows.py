"""The falloff scene with shadows in the Blinn-Phong view: a sphere over a ground plane under a
positional light, at Fragment frequency with shadows and ambient occlusion. Under MPI the plane
and the sphere are split into pieces (D3), so the sphere's shadow falls on pieces other ranks
hold; the view's surface exchange makes it exact.

  mpirun -np 2 build/paraview/bin/vtkshading-pvbatch Examples/ParaView/shadows.py out.png \
      [Face|Vertex|Fragment] [exchange|noexchange]

Prints the frame time and, on rank 0, the bytes of the last surface exchange.
"""
import re
import sys
import time

from paraview.simple import *  # noqa: F403

LoadDistributedPlugin('vtkShading', ns=globals())  # noqa: F405

out = sys.argv[1] if len(sys.argv) > 1 else 'shadows.png'
frequency = sys.argv[2] if len(sys.argv) > 2 else 'Fragment'
exchange = (sys.argv[3] if len(sys.argv) > 3 else 'exchange') == 'exchange'

ground = Plane(Origin=[-2, -2, 0], Point1=[2, -2, 0], Point2=[-2, 2, 0],
               XResolution=64, YResolution=64)
ball = Sphere(Center=[0.3, 0.2, 0.8], Radius=0.5, ThetaResolution=48, PhiResolution=24)
scene = AppendGeometry(Input=[ground, ball])
# Pieces by space, so occluder (sphere) and receiver (plane) parts land on different ranks; one
# ghost layer so that the normals at the seams equal the serial ones.
pieces = ExtractSurface(Input=RedistributeDataSet(Input=scene))
ghosts = GhostCellsGenerator(Input=pieces)
normals = VertexNormals(Input=ghosts, Weighting='Angle')

view = CreateView('BlinnPhongRenderView')
view.ViewSize = [320, 240]
view.OrientationAxesVisibility = 0
view.Background = [0.1, 0.1, 0.12]
view.UseColorPaletteForBackground = 0
view.ShadingFrequency = frequency
view.Shadows = 1
view.AmbientOcclusionSamples = 4
view.ExchangeSurfaces = int(exchange)
view.UseLight = 0  # no light kit: only the positional light below
display = Show(normals, view)
display.Ambient = 0.2
display.Diffuse = 0.8
display.ColorArrayName = ['POINTS', '']
display.DiffuseColor = [0.9, 0.85, 0.8]

light = AddLight(view=view)
light.Coords = 'Scene'
light.Position = [1.5, 1.0, 3.0]
light.FocalPoint = [0, 0, 0]
light.Type = 'Positional'
light.ConeAngle = 90
light.Intensity = 9.0

view.CameraPosition = [0.0, -5.0, 3.5]
view.CameraFocalPoint = [0.0, 0.0, 0.3]
view.CameraViewUp = [0, 0, 1]
view.CameraViewAngle = 30

Render(view)
start = time.perf_counter()
frames = 3
for i in range(frames):
    view.CameraPosition = [0.0, -5.0, 3.5 + 1e-9 * (i + 1)]
    Render(view)
frame = (time.perf_counter() - start) / frames
SaveScreenshot(out, view, ImageResolution=[320, 240])
state = str(view.GetClientSideObject())


def field(name):
    m = re.search(r'\b%s: (\d+)' % name, state)
    return int(m.group(1)) if m else -1


print('vtkshading-example shadows frequency=%s frame_seconds=%.4f exchange=%d'
      ' rank0_bytes_sent=%d rank0_bytes_received=%d exchanges=%d'
      % (frequency, frame, exchange, field('ExchangeBytesSent'),
         field('ExchangeBytesReceived'), field('NumberOfExchanges')))
