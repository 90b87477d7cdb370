"""Strict image comparison for the plugin's tests (run with vtkshading-pvpython):

  compare_images.py TEST.png BASELINE.png TOLERANCE [differ]

Passes when every channel of every pixel is within TOLERANCE (0..255) of the baseline, and the
sizes match; with `differ`, passes only when some pixel is off by more than 16 (the image must
NOT equal the baseline). Prints the largest difference and the pixels over the tolerance.
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def load(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    dims = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    if scalars is None:
        raise RuntimeError('cannot read %s' % path)
    return dims, vtk_to_numpy(scalars).astype(np.int32)[:, :3]


test_dims, test = load(sys.argv[1])
base_dims, base = load(sys.argv[2])
tolerance = int(sys.argv[3])
want_differ = len(sys.argv) > 4 and sys.argv[4] == 'differ'
if test_dims != base_dims:
    print('vtkshading-compare: size %s, baseline %s: FAILED' % (test_dims, base_dims))
    raise SystemExit(1)
diff = np.abs(test - base).max(axis=1)
over = int((diff > tolerance).sum())
largest = int(diff.max())
if want_differ:
    ok = largest > 16
else:
    ok = over == 0
print('vtkshading-compare: largest difference %d/255, %d pixels over %d/255 (%s): %s'
      % (largest, over, tolerance, 'must differ' if want_differ else 'must match',
         'ok' if ok else 'FAILED'))
raise SystemExit(0 if ok else 1)
