# The C++ examples, built the way a user's application is: against the installed vtkShading
# package. Configure with -DCMAKE_PREFIX_PATH=<vtkShading install prefix>.
cmake_minimum_required(VERSION 3.16)
project(vtkShadingExamples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(vtkShading REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS FiltersSources FiltersCore FiltersModeling IOPLY IOImage
  RenderingOpenGL2)

foreach (_example IN ITEMS FrequenciesBunny WeightingSphere FalloffShadows)
  add_executable(${_example} ${_example}.cxx)
  target_link_libraries(${_example} PRIVATE vtkShading::Shading VTK::FiltersSources
    VTK::FiltersCore VTK::FiltersModeling VTK::IOPLY VTK::IOImage VTK::RenderingOpenGL2)
  vtk_module_autoinit(TARGETS ${_example} MODULES VTK::RenderingOpenGL2)
endforeach ()
