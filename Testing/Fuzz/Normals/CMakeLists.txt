# Fuzz harness 1: bytes -> vtkPolyData -> vtkVertexNormals (every weighting, in-place edits).
# The corpus holds small seeds and every crash the fuzzer found (see the file names).
vtkshading_add_fuzzer(NAME normals
  SOURCES FuzzVertexNormals.cxx
  LIBRARIES vtkShading::Filters VTK::CommonDataModel
  LABELS normals)
