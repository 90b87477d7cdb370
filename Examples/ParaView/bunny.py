"""The bunny in the Blinn-Phong view at one frequency (Face, Vertex or Fragment), with the
module's area-weighted vertex normals, a shadow-casting headlight-free key light and AO.

  mpirun -np 2 build/paraview/bin/vtkshading-pvbatch Examples/ParaView/bunny.py \\
      Testing/Data/bunny.ply Vertex out.png
"""
import sys

from paraview.simple import *  # noqa: F403

LoadDistributedPlugin('vtkShading', ns=globals())  # noqa: F405

mesh, frequency, out = sys.argv[1], sys.argv[2], sys.argv[3]

reader = PLYReader(FileNames=[mesh])
pieces = GhostCellsGenerator(Input=ExtractSurface(Input=RedistributeDataSet(Input=reader)))
normals = VertexNormals(Input=pieces, Weighting='Area')

view = CreateView('BlinnPhongRenderView')
view.ViewSize = [300, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.15, 0.15, 0.2]
view.ShadingFrequency = frequency
view.Shadows = 1
view.AmbientOcclusionSamples = 8
view.UseLight = 0
display = Show(normals, view)
display.ColorArrayName = ['POINTS', '']
display.DiffuseColor = [0.85, 0.75, 0.6]
display.Ambient = 0.3
display.Specular = 0.3
display.SpecularPower = 40

light = AddLight(view=view)
light.Coords = 'Scene'
light.Type = 'Directional'
light.Position = [0.3, 0.5, 0.4]
light.FocalPoint = [0, 0.1, 0]
light.Intensity = 1.0

view.CameraPosition = [-0.02, 0.12, 0.45]
view.CameraFocalPoint = [-0.02, 0.11, 0.0]
view.CameraViewUp = [0, 1, 0]
Render(view)
SaveScreenshot(out, view, ImageResolution=[300, 300])
print('vtkshading-example bunny frequency=%s' % frequency)
