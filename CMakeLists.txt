cmake_minimum_required(VERSION 3.16)

project(vtkShading VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
# Executables in bin/ and the Python module in lib/python3/dist-packages/vtkshading/ find the
# installed library through these.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../../..")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_SHARED_LIBS "Build shared libraries" ON)

# The ParaView 5.11 plugin (the `paraview` preset, after bash .ci/setup-paraview) builds the same
# modules against ParaView's VTK 9.2 in ParaView/, instead of the VTK 9.1 build below.
option(VTKSHADING_PARAVIEW_PLUGIN "Build the ParaView 5.11 plugin (ParaView/)" OFF)
if (VTKSHADING_PARAVIEW_PLUGIN)
  enable_testing() # here, so that ctest finds the plugin's tests from the build folder
  add_subdirectory(ParaView)
  return ()
endif ()
option(VTKSHADING_BUILD_TESTING "Build the tests" ON)
option(VTKSHADING_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(VTKSHADING_BUILD_EXAMPLES "Build the examples and the study" ON)
set(VTKSHADING_SANITIZE "" CACHE STRING "Sanitizers to build with (e.g. address,undefined)")

if (VTKSHADING_SANITIZE)
  add_compile_options(-fsanitize=${VTKSHADING_SANITIZE} -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${VTKSHADING_SANITIZE})
endif ()

find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel
  CommonMath CommonSystem RenderingCore RenderingOpenGL2)
# The shading core (Rendering/vtkBlinnPhongCore.h) uses GLM; the CPU reference renderer Embree.
find_package(glm REQUIRED)
find_package(embree 3 REQUIRED)

# Two VTK modules, each described by the vtk.module in its own folder (VTK's and f3d's layout):
# vtkShading::Filters (Filters/, the normals filter) and vtkShading::Rendering (Rendering/, the
# pass and the CPU reference). vtk_module_build adds each folder as a subdirectory; each folder
# also declares its VTK-free core library (linked by no VTK target's headers, see ARCHITECTURE.md).
# The top-level vtk.module is the package's umbrella description (vtkShading::Shading, both
# modules); it is not scanned here (a module in the source root cannot be built from it).
vtk_module_scan(
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Rendering/vtk.module"
  REQUEST_MODULES vtkShading::Filters vtkShading::Rendering
  PROVIDES_MODULES _vtkshading_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${_vtkshading_modules}
  PACKAGE vtkShading
  INSTALL_EXPORT vtkShading
  INSTALL_HEADERS ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtkShading"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vtkShading"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/vtkShading"
  VERSION "${PROJECT_VERSION}"
  SOVERSION "0")

# vtkShading::Shading: both modules, the one target applications link (in the build tree here,
# and in the installed package through vtkShadingConfig.cmake).
add_library(vtkShadingShading INTERFACE)
target_link_libraries(vtkShadingShading INTERFACE vtkShading::Filters vtkShading::Rendering)
add_library(vtkShading::Shading ALIAS vtkShadingShading)

# The package users find with find_package(vtkShading).
include(CMakePackageConfigHelpers)
configure_package_config_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/CMake/vtkShadingConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/vtkShadingConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vtkShading")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/vtkShadingConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/vtkShadingConfig.cmake"
  "${CMAKE_BINARY_DIR}/vtkShadingConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vtkShading")
install(FILES Testing/Data/bunny.ply DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/vtkShading")

# Python wrapping with VTK's own tools, next to Debian's python3-vtk9 (`vtkmodules`).
option(VTKSHADING_WRAP_PYTHON "Wrap the module for Python" ON)
if (VTKSHADING_WRAP_PYTHON)
  # Debian's VTK Python is built for /usr/bin/python3; prefer it over other interpreters on PATH.
  if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif ()
  find_package(Python3 3.6 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(VTK 9.1 REQUIRED COMPONENTS Python)
  include("${VTK_DIR}/vtkModuleWrapPython.cmake")
  vtk_module_python_default_destination(_vtkshading_python_destination)
  vtk_module_wrap_python(
    MODULES ${_vtkshading_modules}
    TARGET vtkShading::vtkshadingpython
    WRAPPED_MODULES _vtkshading_wrapped_modules
    PYTHON_PACKAGE "vtkshading"
    MODULE_DESTINATION "${_vtkshading_python_destination}"
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/vtkShading"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_EXPORT vtkShadingPython
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF)
  # The package's __init__.py imports the wrapped module (and VTK's dependencies first).
  file(WRITE "${CMAKE_BINARY_DIR}/${_vtkshading_python_destination}/vtkshading/__init__.py"
    "\"\"\"vtkShading: physically honest local shading for VTK.\"\"\"\n"
    "import vtkmodules.vtkCommonCore  # noqa: F401 (VTK's types first)\n"
    "import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL2 overrides)\n"
    "from .vtkShadingFilters import *  # noqa: F401,F403\n"
    "from .vtkShadingRendering import *  # noqa: F401,F403\n")
  install(FILES "${CMAKE_BINARY_DIR}/${_vtkshading_python_destination}/vtkshading/__init__.py"
    DESTINATION "${_vtkshading_python_destination}/vtkshading")
  set(VTKSHADING_PYTHONPATH "${CMAKE_BINARY_DIR}/${_vtkshading_python_destination}")
endif ()

set(VTKSHADING_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data")

if (VTKSHADING_BUILD_TESTING)
  enable_testing()
endif ()

# find_package(VTK ... COMPONENTS ${ARGN}) for a directory whose programs use
# VTK::InteractionStyle (directly, or through the charts): it depends on VTK::mpi, whose
# find_package(MPI COMPONENTS C) needs the C language, and the dependency targets this
# find_package imports (MPI::MPI_C, JsonCpp::JsonCpp, ...) must be visible at the top level, where
# the VTK:: targets were first imported and their link interfaces are resolved.
macro (vtkshading_find_vtk_components)
  enable_language(C)
  find_package(VTK 9.1 REQUIRED COMPONENTS ${ARGN})
  get_property(_vtkshading_imported DIRECTORY PROPERTY IMPORTED_TARGETS)
  foreach (_vtkshading_target IN LISTS _vtkshading_imported)
    if (NOT _vtkshading_target MATCHES "^(VTK|X11)::")
      set_property(TARGET ${_vtkshading_target} PROPERTY IMPORTED_GLOBAL TRUE)
    endif ()
  endforeach ()
endmacro ()

# Helpers shared by the examples and the tests (Testing may use Examples, never the reverse).
if (VTKSHADING_BUILD_EXAMPLES OR VTKSHADING_BUILD_TESTING)
  add_subdirectory(Examples/Common)
endif ()

if (VTKSHADING_BUILD_EXAMPLES)
  add_subdirectory(Examples)
endif ()

if (VTKSHADING_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
