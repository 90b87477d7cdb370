"""Bad input through the proxies, under pvbatch (and mpirun): an unknown weighting string is a
ValueError; a mesh without polygons and a mesh with NaN points give the filter's error and an
empty output, on every rank, and the view still renders them; LightVisibility with a NaN light or
without polygons gives an error and no arrays. Prints `vtkshading-check: ok`."""
import builtins

from paraview.simple import *  # noqa: F403

LoadDistributedPlugin('vtkShading', ns=globals())  # noqa: F405

checks = {}
try:
    VertexNormals(Input=Sphere(), Weighting='Bogus')  # noqa: F405
    checks['unknown weighting rejected'] = False
except ValueError:
    checks['unknown weighting rejected'] = True

points_only = VertexNormals(Input=PointSource(NumberOfPoints=50))  # noqa: F405
points_only.UpdatePipeline()
checks['no polygons: empty output'] = points_only.GetDataInformation().GetNumberOfPoints() == 0

nan_mesh = ProgrammableSource(OutputDataSetType='vtkPolyData')  # noqa: F405
nan_mesh.Script = """
import math
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
pts = vtkPoints()
for p in [(0, 0, 0), (1, 0, 0), (math.nan, 1, 0)]:
    pts.InsertNextPoint(p)
tris = vtkCellArray()
tris.InsertNextCell(3, [0, 1, 2])
out = self.GetPolyDataOutput()
out.SetPoints(pts)
out.SetPolys(tris)
"""
nan_normals = VertexNormals(Input=nan_mesh)  # noqa: F405
nan_normals.UpdatePipeline()
checks['NaN points: empty output'] = nan_normals.GetDataInformation().GetNumberOfPoints() == 0

# LightVisibility: a NaN light is refused (then there is no light: an error and no arrays); a
# mesh without polygons gets an error and no arrays; neither leaves a rank waiting in the exchange.
nan_light = LightVisibility(Input=Sphere(), PointLights=[float('nan'), 0, 0, 1])  # noqa: F405
nan_light.UpdatePipeline()
checks['NaN light: no arrays'] = (
    nan_light.GetDataInformation().GetPointDataInformation().GetArrayInformation('Irradiance')
    is None and nan_light.GetDataInformation().GetNumberOfPoints() > 0)
no_polys = LightVisibility(Input=PointSource(NumberOfPoints=50))  # noqa: F405
no_polys.UpdatePipeline()
checks['LightVisibility without polygons: no arrays'] = (
    no_polys.GetDataInformation().GetPointDataInformation().GetArrayInformation('Irradiance')
    is None)
lit = LightVisibility(Input=Sphere(), PointLights=[0, 0, 3, 9])  # noqa: F405
lit.UpdatePipeline()
checks['LightVisibility of a sphere: arrays'] = (
    lit.GetDataInformation().GetPointDataInformation().GetArrayInformation('Irradiance')
    is not None)

view = CreateView('BlinnPhongRenderView')  # noqa: F405
view.Shadows = 1
view.AmbientOcclusionSamples = 2
for source in (points_only, nan_normals):
    Show(source, view)  # noqa: F405
Render(view)  # noqa: F405
checks['rendered'] = True
for name, ok in checks.items():
    print('vtkshading-bad-input %s: %s' % (name, 'ok' if ok else 'FAILED'))
print('vtkshading-check: %s' % ('ok' if builtins.all(checks.values()) else 'FAILED'))
