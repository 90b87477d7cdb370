add_subdirectory(Study)
add_subdirectory(vtkshade)
