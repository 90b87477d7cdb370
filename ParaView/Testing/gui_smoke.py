"""GUI smoke test (paraview --test-script=gui_smoke.py --exit): the GUI's Python loads the
plugin, builds VertexNormals, shows it in a BlinnPhongRenderView with shadows and renders; the
result goes to the file named by VTKSHADING_GUI_RESULT (the test checks it)."""
import os

from paraview.simple import *  # noqa: F403

result = []
try:
    LoadDistributedPlugin('vtkShading', ns=globals())  # noqa: F405
    normals = VertexNormals(Input=Sphere(), Weighting='Angle')  # noqa: F405
    normals.UpdatePipeline()
    view = CreateView('BlinnPhongRenderView')  # noqa: F405
    view.ShadingFrequency = 'Vertex'
    view.Shadows = 1
    Show(normals, view)  # noqa: F405
    Render(view)  # noqa: F405
    arrays = normals.PointData.keys()
    result.append('vtkshading-gui: %s view=%s arrays=%s' % (
        'ok' if 'Normals' in arrays else 'FAILED', view.GetXMLName(), ','.join(arrays)))
except Exception as e:  # reported through the result file, so the GUI still exits
    result.append('vtkshading-gui: FAILED %s' % e)
with open(os.environ['VTKSHADING_GUI_RESULT'], 'w') as f:
    f.write('\n'.join(result) + '\n')
