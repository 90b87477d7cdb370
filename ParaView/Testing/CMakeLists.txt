# The plugin's tests: the Examples/ParaView scripts under pvbatch on a virtual display, at np 1
# and 2 (and 3 for the normals), each image compared strictly with its baseline, and the GUI
# loading the plugin. Each test runs vtkshading-pv-test (below).
find_package(MPI REQUIRED COMPONENTS C)
set(VTKSHADING_PVBATCH "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/vtkshading-pvbatch")
set(_vtkshading_pv_run "${CMAKE_CURRENT_BINARY_DIR}/vtkshading-pv-run")
configure_file(vtkshading-pv-run.in "${_vtkshading_pv_run}" @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ
  WORLD_EXECUTE)

set(_vtkshading_examples "${PROJECT_SOURCE_DIR}/Examples/ParaView")
set(_vtkshading_baselines "${CMAKE_CURRENT_SOURCE_DIR}/Baseline")
set(_vtkshading_out "${CMAKE_CURRENT_BINARY_DIR}/out")
file(MAKE_DIRECTORY "${_vtkshading_out}")
set(_vtkshading_pvpython "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/vtkshading-pvpython")
set(_vtkshading_compare "${CMAKE_CURRENT_SOURCE_DIR}/compare_images.py")

# vtkshading_pv_test(NAME NP np SCRIPT script [ARGS ...] [EXPECT regex]
#                    [IMAGE out.png BASELINE base.png [DIFFER]])
function (vtkshading_pv_test name)
  cmake_parse_arguments(PARSE_ARGV 1 t "DIFFER" "NP;SCRIPT;EXPECT;IMAGE;BASELINE" "ARGS")
  set(log "${_vtkshading_out}/${name}.log")
  set(script "${t_SCRIPT}")
  if (NOT IS_ABSOLUTE "${script}")
    set(script "${_vtkshading_examples}/${script}")
  endif ()
  set(cmd "'${_vtkshading_pv_run}' ${t_NP} '${log}' '${script}'")
  foreach (arg IN LISTS t_ARGS)
    string(APPEND cmd " '${arg}'")
  endforeach ()
  if (t_EXPECT)
    string(APPEND cmd " && grep -q -E '${t_EXPECT}' '${log}'")
  endif ()
  if (t_IMAGE)
    string(APPEND cmd " && '${_vtkshading_pvpython}' '${_vtkshading_compare}' '${t_IMAGE}'"
      " '${_vtkshading_baselines}/${t_BASELINE}' 2")
    if (t_DIFFER)
      string(APPEND cmd " differ")
    endif ()
  endif ()
  add_test(NAME "paraview.${name}" COMMAND bash -c "${cmd}")
  set_tests_properties("paraview.${name}" PROPERTIES LABELS "paraview" TIMEOUT 900
    PROCESSORS ${t_NP})
endfunction ()

set(_bunny "${PROJECT_SOURCE_DIR}/Testing/Data/bunny.ply")
foreach (np IN ITEMS 1 2)
  foreach (frequency IN ITEMS Face Vertex Fragment)
    vtkshading_pv_test("bunny.${frequency}.np${np}" NP ${np} SCRIPT bunny.py
      ARGS "${_bunny}" ${frequency} "${_vtkshading_out}/bunny-${frequency}-np${np}.png"
      EXPECT "vtkshading-example bunny"
      IMAGE "${_vtkshading_out}/bunny-${frequency}-np${np}.png"
      BASELINE "bunny-${frequency}.png")
  endforeach ()
  vtkshading_pv_test("shadows.np${np}" NP ${np} SCRIPT shadows.py
    ARGS "${_vtkshading_out}/shadows-np${np}.png" Fragment exchange
    EXPECT "vtkshading-example shadows"
    IMAGE "${_vtkshading_out}/shadows-np${np}.png" BASELINE "shadows.png")
endforeach ()
# Without the surface exchange the sphere's shadow is cut at the piece boundary: the image must
# differ from the serial one, so the cross-rank test above can fail.
vtkshading_pv_test("shadows.noexchange.np2" NP 2 SCRIPT shadows.py
  ARGS "${_vtkshading_out}/shadows-noexchange-np2.png" Fragment noexchange
  EXPECT "vtkshading-example shadows"
  IMAGE "${_vtkshading_out}/shadows-noexchange-np2.png" BASELINE "shadows.png" DIFFER)
foreach (np IN ITEMS 1 2 3)
  vtkshading_pv_test("normals.ghosts.np${np}" NP ${np} SCRIPT normals_ghosts.py
    ARGS "${_bunny}" "${_vtkshading_out}/normals-np${np}.png" ghosts
    EXPECT "vtkshading-check: ok"
    IMAGE "${_vtkshading_out}/normals-np${np}.png" BASELINE "normals.png")
endforeach ()
vtkshading_pv_test("normals.noghosts.np2" NP 2 SCRIPT normals_ghosts.py
  ARGS "${_bunny}" "${_vtkshading_out}/normals-noghosts-np2.png" noghosts
  EXPECT "vtkshading-check: ok")

# Light as data across pieces: every cell's LightVisibility and Irradiance equal the serial ones
# with the occluder exchange; without it, at np 2, shadows stop at piece boundaries (some cells
# differ), so the check can fail.
foreach (np IN ITEMS 1 2 3)
  vtkshading_pv_test("light_visibility.np${np}" NP ${np} SCRIPT light_visibility.py
    ARGS "${_bunny}" exchange EXPECT "vtkshading-check: ok")
endforeach ()
vtkshading_pv_test("light_visibility.noexchange.np2" NP 2 SCRIPT light_visibility.py
  ARGS "${_bunny}" noexchange EXPECT "vtkshading-check: ok")

# Bad input through the proxies: errors, empty outputs, no crash and no rank left waiting.
foreach (np IN ITEMS 1 2)
  vtkshading_pv_test("bad_input.np${np}" NP ${np}
    SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/bad_input.py" EXPECT "vtkshading-check: ok")
endforeach ()

# The GUI loads the plugin (on the virtual display): gui_smoke.py runs at startup and writes its
# result, then the empty test gui_exit.py plays and the GUI exits.
set(_vtkshading_gui_result "${_vtkshading_out}/gui-result.txt")
add_test(NAME paraview.gui.smoke COMMAND bash -c
  "rm -f '${_vtkshading_gui_result}' && VTKSHADING_GUI_RESULT='${_vtkshading_gui_result}' \
  timeout -k 10 300 xvfb-run -a -n $((600 + RANDOM % 3000)) -s '-screen 0 1280x1024x24 -noreset' \
  '${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/vtkshading-paraview' \
  '--script=${CMAKE_CURRENT_SOURCE_DIR}/gui_smoke.py' \
  '--test-script=${CMAKE_CURRENT_SOURCE_DIR}/gui_exit.py' --exit && \
  cat '${_vtkshading_gui_result}' && grep -q 'vtkshading-gui: ok' '${_vtkshading_gui_result}'")
set_tests_properties(paraview.gui.smoke PROPERTIES LABELS "paraview" TIMEOUT 400)
