# The study checker must pass the smoke run's folder and fail each broken copy of it.
function (expect_checker dir expected what)
  execute_process(COMMAND "${CHECKER}" "${dir}" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  if ((expected STREQUAL "pass" AND NOT rc EQUAL 0) OR (expected STREQUAL "fail" AND rc EQUAL 0))
    message(FATAL_ERROR "checker on ${what}: expected to ${expected}, exit ${rc}\n${out}")
  endif ()
  message("${what}: ${expected}s as expected")
endfunction ()

function (fresh_copy name)
  file(REMOVE_RECURSE "${WORK}/${name}")
  file(MAKE_DIRECTORY "${WORK}/${name}")
  file(GLOB files "${DIR}/*")
  file(COPY ${files} DESTINATION "${WORK}/${name}")
endfunction ()

fresh_copy(control)
expect_checker("${WORK}/control" pass "the unmodified copy")

# 1. The error of the coarsest sphere Fragment/area row made tiny: error then rises.
fresh_copy(rising)
file(STRINGS "${WORK}/rising/results.csv" lines)
set(done FALSE)
set(text "")
foreach (line IN LISTS lines)
  if (NOT done AND line MATCHES "^sphere,gpu-pass,fragment,area,float,")
    string(REPLACE "," ";" fields "${line}")
    list(REMOVE_AT fields 9) # rmse (after surface ... precision, readback, triangles, effects, reference)
    list(INSERT fields 9 "1e-06")
    string(REPLACE ";" "," line "${fields}")
    set(done TRUE)
  endif ()
  string(APPEND text "${line}\n")
endforeach ()
if (NOT done)
  message(FATAL_ERROR "no sphere Fragment row to modify")
endif ()
file(WRITE "${WORK}/rising/results.csv" "${text}")
expect_checker("${WORK}/rising" fail "a CSV whose error rises")

# 2. A truncated row.
fresh_copy(truncated)
file(APPEND "${WORK}/truncated/results.csv" "sphere,gpu-pass,fragment\n")
expect_checker("${WORK}/truncated" fail "a CSV with a short row")

# 3. A figure that is not a PNG.
fresh_copy(badpng)
file(WRITE "${WORK}/badpng/figure8.png" "not a png")
expect_checker("${WORK}/badpng" fail "a broken figure8.png")

# 4. A report without the environment.
fresh_copy(noenv)
file(READ "${WORK}/noenv/report.md" md)
string(REPLACE "OpenGL renderer: " "renderer " md "${md}")
file(WRITE "${WORK}/noenv/report.md" "${md}")
expect_checker("${WORK}/noenv" fail "a report without the OpenGL renderer")
