# A tiny application outside the vtkShading build: it uses the installed package the way a user
# would. Configure it with -DCMAKE_PREFIX_PATH=<vtkShading install prefix> (see .ci/consumer-check).
cmake_minimum_required(VERSION 3.16)
project(vtkShadingConsumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(vtkShading REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources)

add_executable(vtkshading-consumer main.cxx)
target_link_libraries(vtkshading-consumer PRIVATE vtkShading::Shading VTK::FiltersSources)
