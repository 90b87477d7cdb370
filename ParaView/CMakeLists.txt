# The ParaView 5.11 plugin (cmake --preset paraview, after bash .ci/setup-paraview): the same two
# modules as the VTK 9.1 build (Filters/vtk.module, Rendering/vtk.module), built against
# ParaView's own VTK 9.2, plus the view module (Views/), through paraview_add_plugin. The
# top-level CMakeLists.txt comes here instead of its VTK 9.1 build when
# VTKSHADING_PARAVIEW_PLUGIN is on.

# ParaView's Python is Debian's /usr/bin/python3 (3.11); it must be found before ParaView.
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif ()
find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter Development.Module)
enable_language(C) # VTK::mpi's find_package(MPI COMPONENTS C), inside find_package(ParaView)
# RemotingViews only: plain find_package(ParaView) also asks for the Qt development files.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)
find_package(glm REQUIRED)
find_package(embree 3 REQUIRED)

get_filename_component(_vtkshading_pv_prefix "${ParaView_DIR}/../../../.." ABSOLUTE)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS _vtkshading_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  PLUGINS ${_vtkshading_plugins}
  PLUGINS_FILE_NAME "vtkshading.plugins.xml"
  TARGET vtkShading::paraview_plugins)

# The wrappers: ParaView's executables with the plugin list, so that a script's
# LoadDistributedPlugin('vtkShading', ns=globals()) finds the plugin.
set(VTKSHADING_PLUGINS_FILE
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/vtkshading.plugins.xml")
foreach (_exe IN ITEMS pvbatch pvpython paraview)
  set(VTKSHADING_PARAVIEW_EXECUTABLE "${_vtkshading_pv_prefix}/bin/${_exe}")
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/vtkshading-wrapper.in"
    "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/vtkshading-${_exe}" @ONLY
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
    WORLD_READ WORLD_EXECUTE)
endforeach ()

option(VTKSHADING_BUILD_TESTING "Build the plugin's tests" ON)
if (VTKSHADING_BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
