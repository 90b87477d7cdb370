# Fuzz harness 4: vtkshade's readers, validation and command line (FuzzReaders.cxx); needs the
# examples (vtkshade_steps).
if (TARGET vtkshade_steps)
  vtkshading_add_fuzzer(NAME readers
    SOURCES FuzzReaders.cxx
    LIBRARIES vtkshade_steps vtkshading_fuzz_input
    REPLAY_ARGS --random 600) # half the cases fork a reader: fewer than the default count
endif ()
