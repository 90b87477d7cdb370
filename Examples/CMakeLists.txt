add_subdirectory(Study)
