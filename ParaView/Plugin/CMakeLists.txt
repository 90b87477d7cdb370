# The vtkShading plugin: the project's two modules (built from their own vtk.module files, with
# their VTK-free cores) and the view module, and the server-manager XML of their proxies.
set(_vtkshading_root "${CMAKE_CURRENT_SOURCE_DIR}/../..")
paraview_add_plugin(vtkShading
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES vtkShading::Filters vtkShading::Rendering vtkShading::ParaViewViews
  MODULE_FILES
    "${_vtkshading_root}/Filters/vtk.module"
    "${_vtkshading_root}/Rendering/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Views/vtk.module"
  SERVER_MANAGER_XML vtkShading.xml
  XML_DOCUMENTATION OFF)
