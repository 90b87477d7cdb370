# Runs `EXE --smoke --out DIR` and checks its exit status, its progress line (stderr) and that the
# last line of its output is DIR's absolute path.
file(REMOVE_RECURSE "${DIR}")
execute_process(COMMAND "${EXE}" --smoke --out "${DIR}" RESULT_VARIABLE rc
  OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}")
if (NOT rc EQUAL 0)
  message("${err}")
  message(FATAL_ERROR "vtkshading-study exited with ${rc}")
endif ()
if (NOT err MATCHES "\\[[0-9]+/[0-9]+\\] [a-z]+ .* s elapsed, ~ *[0-9]+ s left")
  message(FATAL_ERROR "no progress line (done/total, time left) on stderr:\n${err}")
endif ()
string(STRIP "${out}" out)
string(REGEX REPLACE "^.*\n" "" last "${out}")
get_filename_component(real "${DIR}" REALPATH)
if (NOT last STREQUAL real)
  message(FATAL_ERROR "the last line is '${last}', not the output folder '${real}'")
endif ()
