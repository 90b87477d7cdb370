find_package(VTK 9.1 REQUIRED COMPONENTS FiltersCore FiltersSources IOPLY)
add_executable(vtkshading-study vtkshading-study.cxx)
target_include_directories(vtkshading-study PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Common")
target_compile_definitions(vtkshading-study PRIVATE
  VTKSHADING_DATA_DIR="${VTKSHADING_DATA_DIR}"
  VTKSHADING_INSTALLED_DATA_DIR="${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATAROOTDIR}/vtkShading")
target_link_libraries(vtkshading-study PRIVATE vtkShading::Shading VTK::FiltersCore
  VTK::FiltersSources VTK::IOPLY)
install(TARGETS vtkshading-study RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
