# vtkShading::Filters (described by Filters/vtk.module).

# The VTK-free core of the filter (TTK's base-library habit): the face and vertex-normal weights,
# header-only, standard library and SSE2 and AVX intrinsics alone. A target that links no VTK:
# whatever includes only it (Testing/Cxx/TestNormalsCore.cxx) proves the header needs no VTK.
add_library(vtkShadingNormalsCore INTERFACE)
target_include_directories(vtkShadingNormalsCore INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")

# vtkVertexNormals runs in stages, one private file each (see vtkVertexNormals.cxx); the private
# headers are not installed.
vtk_module_add_module(vtkShading::Filters
  CLASSES vtkVertexNormals
  SOURCES
    vtkVertexNormalsAccumulate.cxx
    vtkVertexNormalsCellNormals.cxx
    vtkVertexNormalsPoints.cxx
    vtkVertexNormalsTopology.cxx
  PRIVATE_HEADERS
    vtkShadingNormalsCore.h
    vtkShadingNormalsCoreBatch.txx
    vtkShadingNormalsCoreSIMD.h
    vtkVertexNormalsAccumulate.h
    vtkVertexNormalsCellNormals.h
    vtkVertexNormalsPoints.h
    vtkVertexNormalsSMP.h
    vtkVertexNormalsTopology.h)
vtk_module_link(vtkShading::Filters PRIVATE vtkShadingNormalsCore)
# Determinism: no contraction into FMA, so every thread and inlined copy rounds the same way.
vtk_module_compile_options(vtkShading::Filters PRIVATE -ffp-contract=off)
