# vtkShading::ParaViewViews (described by ParaView/Views/vtk.module; built only by the plugin).
vtk_module_add_module(vtkShading::ParaViewViews
  CLASSES
    vtkPVBlinnPhongRenderView
    vtkPVLightVisibility
  SOURCES
    vtkBlinnPhongSurfaceExchange.cxx
  PRIVATE_HEADERS
    vtkBlinnPhongSurfaceExchange.h)
