# Helpers shared by the example programs (vtkshade, the study) and, since Testing may use
# Examples, by the tests and benchmarks: real headers with their sources, one static library.
# Added by the top level before Examples/ and Testing/, whichever of them is built.
