add_executable(vtkshading-bench-normals BenchVertexNormals.cxx)
target_link_libraries(vtkshading-bench-normals PRIVATE vtkShading::Shading vtkshading_testcommon
  VTK::FiltersCore VTK::FiltersSources VTK::FiltersModeling VTK::IOPLY)
# A quick run of the benchmark executable keeps it working (a smoke test, no timing asserted).
add_test(NAME BenchVertexNormalsSmoke COMMAND vtkshading-bench-normals --quick)
set_tests_properties(BenchVertexNormalsSmoke PROPERTIES LABELS "bench")
