# vtkshade: the command-line renderer (installed), its image checker and its CTest cases ("cli").
# InteractionStyle (for --interactive) needs the top level's vtkshading_find_vtk_components.
vtkshading_find_vtk_components(RenderingOpenGL2 RenderingCore InteractionStyle
  FiltersCore FiltersGeometry IOGeometry IOLegacy IOPLY IOXML IOImage)

# Everything but main() is a static library, so that the fuzz harnesses (Testing/Fuzz/Readers)
# call the same code.
add_library(vtkshade_steps STATIC vtkshadeArguments.cxx vtkshadeErrors.cxx
  vtkshadeIrradiance.cxx vtkshadeLoad.cxx vtkshadeOFF.cxx vtkshadeOutput.cxx vtkshadeScene.cxx
  vtkshadeValidate.cxx)
target_include_directories(vtkshade_steps PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vtkshade_steps PUBLIC vtkShading::Shading vtkshading_examples_common
  VTK::RenderingOpenGL2 VTK::RenderingCore VTK::InteractionStyle VTK::FiltersCore
  VTK::FiltersGeometry VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::IOImage)
add_executable(vtkshade vtkshade.cxx)
target_link_libraries(vtkshade PRIVATE vtkshade_steps)
vtk_module_autoinit(TARGETS vtkshade_steps vtkshade
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
install(TARGETS vtkshade RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if (NOT VTKSHADING_BUILD_TESTING)
  return ()
endif ()
add_executable(vtkshade-checkpng vtkshade-checkpng.cxx)
target_link_libraries(vtkshade-checkpng PRIVATE VTK::IOImage VTK::CommonDataModel)

set(_dir "${CMAKE_CURRENT_BINARY_DIR}/Testing")
set(_bunny "${PROJECT_SOURCE_DIR}/Testing/Data/bunny.ply")
set(_run "${CMAKE_CURRENT_SOURCE_DIR}/RunCase.cmake")

add_test(NAME vtkshade.MakeInputs
  COMMAND "${CMAKE_COMMAND}" "-DDIR=${_dir}" -P "${CMAKE_CURRENT_SOURCE_DIR}/MakeInputs.cmake")
set_tests_properties(vtkshade.MakeInputs PROPERTIES LABELS "cli" FIXTURES_SETUP vtkshade_inputs)

# vtkshade_ok(NAME PNG SIZE [STDOUT regex] [FILE path [FILE_REGEX regex]] [CHECK args...]
# ARGS ...): renders and checks the image (and that FILE is written, its text matching
# FILE_REGEX); CHECK: more arguments of vtkshade-checkpng (comparisons with another image).
function (vtkshade_ok name png size)
  cmake_parse_arguments(PARSE_ARGV 3 _ok "" "STDOUT;FILE;FILE_REGEX" "ARGS;CHECK")
  string(REPLACE ";" "|" _args "${_ok_ARGS}")
  set(_extra)
  foreach (_key IN ITEMS STDOUT FILE FILE_REGEX)
    if (DEFINED _ok_${_key})
      # A ';' would split the -D argument (and leave only the regex's start to be checked).
      string(REPLACE ";" "." _value "${_ok_${_key}}")
      list(APPEND _extra "-D${_key}=${_value}")
    endif ()
  endforeach ()
  if (DEFINED _ok_CHECK)
    string(REPLACE ";" "|" _check "${_ok_CHECK}")
    list(APPEND _extra "-DCHECK=${_check}")
  endif ()
  add_test(NAME vtkshade.${name} COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:vtkshade>"
    "-DARGS=${_args}" -DEXPECT=ok "-DPNG=${_dir}/${png}" -DSIZE=${size}
    "-DCHECKER=$<TARGET_FILE:vtkshade-checkpng>" ${_extra} -P "${_run}")
  set_tests_properties(vtkshade.${name} PROPERTIES LABELS "cli" TIMEOUT 300
    FIXTURES_REQUIRED vtkshade_inputs)
endfunction ()

# vtkshade_fail(NAME [STDERR regex] ARGS ...): a bad input or command line.
function (vtkshade_fail name)
  cmake_parse_arguments(PARSE_ARGV 1 _bad "" "STDERR" "ARGS")
  string(REPLACE ";" "|" _args "${_bad_ARGS}")
  set(_stderr)
  if (DEFINED _bad_STDERR)
    string(REPLACE ";" "." _stderr "-DSTDERR=${_bad_STDERR}") # see vtkshade_ok
  endif ()
  add_test(NAME vtkshade.Bad.${name} COMMAND "${CMAKE_COMMAND}" "-DEXE=$<TARGET_FILE:vtkshade>"
    "-DARGS=${_args}" -DEXPECT=fail ${_stderr} -P "${_run}")
  set_tests_properties(vtkshade.Bad.${name} PROPERTIES LABELS "cli" TIMEOUT 120
    FIXTURES_REQUIRED vtkshade_inputs)
endfunction ()

# The shipped bunny at each frequency with the defaults (GPU pass under xvfb-run).
foreach (_freq IN ITEMS face vertex fragment)
  vtkshade_ok(Bunny.${_freq} bunny_${_freq}.png 800x600
    STDOUT "frequency: ${_freq}.*time: load [0-9.]+ s, normals [0-9.]+ s, render [0-9.]+ s \\(gpu"
    ARGS "${_bunny}" -o "${_dir}/bunny_${_freq}.png" --frequency ${_freq})
endforeach ()
vtkshade_ok(Bunny.Default bunny_default.png 800x600 STDOUT "normals: area.*frequency: fragment"
  ARGS "${_bunny}" -o "${_dir}/bunny_default.png")
foreach (_freq IN ITEMS face vertex fragment)
  vtkshade_ok(Bunny.CPU.${_freq} bunny_cpu_${_freq}.png 320x240 STDOUT "\\(cpu, 320x240\\)"
    ARGS "${_bunny}" -o "${_dir}/bunny_cpu_${_freq}.png" --cpu --size 320x240
    --frequency ${_freq})
endforeach ()
vtkshade_ok(Bunny.Options bunny_options.png 400x500 STDOUT "2 lights"
  ARGS "${_bunny}" -o "${_dir}/bunny_options.png" --size 400x500 --weighting max
  --light 10,12,20,500 --light -15,5,10,150,1,0.6,0.3 --ambient 0.3,0.3,0.4
  --specular 0.6,300 --camera 40,20,1.3)
foreach (_w IN ITEMS uniform angle)
  vtkshade_ok(Bunny.Weighting.${_w} bunny_${_w}.png 320x240 STDOUT "normals: ${_w}"
    ARGS "${_bunny}" -o "${_dir}/bunny_${_w}.png" --size 320x240 --weighting ${_w})
endforeach ()
vtkshade_ok(Bunny.ShadowsAO bunny_shadows_ao.png 320x240 STDOUT "shadows; AO 8 rays.*\\(gpu"
  ARGS "${_bunny}" -o "${_dir}/bunny_shadows_ao.png" --size 320x240 --shadows --ao 8)
vtkshade_ok(Bunny.ShadowsAO.CPU bunny_shadows_ao_cpu.png 320x240 STDOUT "shadows; AO 8 rays.*\\(cpu"
  ARGS "${_bunny}" -o "${_dir}/bunny_shadows_ao_cpu.png" --size 320x240 --shadows --ao 8 --cpu)
# --write-irradiance: the mesh with vtkLightVisibility's arrays (default rig: 3 lights; AO 8).
string(CONCAT _arrays "<PolyData>.*Name=\"LightVisibility\" NumberOfComponents=\"3\""
  ".*Name=\"Irradiance\".*Name=\"AmbientOcclusion\"")
vtkshade_ok(Bunny.Irradiance bunny_irradiance.png 160x120
  STDOUT "irradiance: 3 lights, AO 8 rays, [0-9]+ rays in [0-9.]+ s.*wrote .*bunny_irradiance.vtp"
  FILE "${_dir}/bunny_irradiance.vtp" FILE_REGEX "${_arrays}"
  ARGS "${_bunny}" -o "${_dir}/bunny_irradiance.png" --size 160x120 --cpu --shadows --ao 8
  --write-irradiance "${_dir}/bunny_irradiance.vtp")
vtkshade_ok(Bunny.Progress bunny_progress.png 160x120 STDOUT "normals: 100%"
  ARGS "${_bunny}" -o "${_dir}/bunny_progress.png" --size 160x120 --progress)
vtkshade_ok(Bunny.NoDisplay bunny_nodisplay.png 160x120 STDOUT "no X display.*\\(cpu"
  ARGS "${_bunny}" -o "${_dir}/bunny_nodisplay.png" --size 160x120)
set_property(TEST vtkshade.Bunny.NoDisplay PROPERTY ENVIRONMENT "DISPLAY=")
vtkshade_ok(Bunny.Quiet bunny_quiet.png 160x120 STDOUT "^$"
  ARGS "${_bunny}" -o "${_dir}/bunny_quiet.png" --size 160x120 --quiet)

# Every reader: a tetrahedron in each format.
foreach (_file IN ITEMS tet.obj tet.stl tet.vtk tetgrid.vtk tet.vtp tet.gltf)
  vtkshade_ok(Format.${_file} ${_file}.png 200x200
    ARGS "${_dir}/${_file}" -o "${_dir}/${_file}.png" --size 200x200 --camera 30,20,1)
endforeach ()

# Binary STL: a correct count, and a zero count (common in the wild; the reader counts by the
# file's length). A header that claims more triangles than the file holds is refused before
# vtkSTLReader would size its arrays by it (4e9 triangles: about 200 GB).
foreach (_file IN ITEMS tet_binary.stl tet_binary_nocount.stl)
  vtkshade_ok(Format.${_file} ${_file}.png 200x200 STDOUT "mesh: 4 points, 4 triangles"
    ARGS "${PROJECT_SOURCE_DIR}/Testing/Data/${_file}" -o "${_dir}/${_file}.png" --size 200x200
    --camera 30,20,1)
endforeach ()
vtkshade_fail(TruncatedBinarySTL
  STDERR "truncated_binary.stl': truncated binary STL \\(its header claims 4000000000 triangles, the file holds 1\\)"
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data/truncated_binary.stl" -o "${_dir}/x.png")

# Upper-case extensions reach the reader (vtkGLTFReader compares ".glb" case by case).
vtkshade_ok(Format.UpperGLTF tet_upper.png 200x200
  ARGS "${_dir}/tet_upper.GLTF" -o "${_dir}/tet_upper.png" --size 200x200 --camera 30,20,1)
# Denormal and underflowing numbers are finite numbers.
vtkshade_ok(Denormal bunny_denormal.png 64x48
  ARGS "${_bunny}" -o "${_dir}/bunny_denormal.png" --size 64x48 --cpu
  --ambient 4.9e-324,1e-310,1e-400)

# OFF (vtkshadeOFF): quads and triangles with comments, COFF with colours, ModelNet's header.
foreach (_file IN ITEMS house.off house_colour.off house_modelnet.OFF)
  vtkshade_ok(OFF.${_file} ${_file}.png 200x200 STDOUT "mesh: 9 points, 14 triangles"
    ARGS "${_dir}/${_file}" -o "${_dir}/${_file}.png" --size 200x200 --camera 30,20,1)
endforeach ()
# Malformed OFF files: one error line each.
foreach (_case IN ITEMS "nocounts|no vertex and face counts" "onecount|expected the counts"
    "negative|vertex count '-3' is negative" "fraction|face count '1.5' is not an integer"
    "wordcount|vertex count 'three' is not a number"
    "range|line 6: face 0: the vertex index 7 is out of range \\[0, 3\\)"
    "truncated_vertices|truncated: 4 vertices declared, 2 found"
    "truncated_faces|truncated: 2 faces declared, 1 found"
    "short_face|face 0 lists 3 of its 4 vertex indices" "twogon|face 0 has 2 vertices"
    "nan|vertex 1: 'banana' is not a finite number" "overflow|'1e999' is not a finite number"
    "garbage|not an OFF file" "binary|binary OFF is not supported" "4d|unsupported OFF variant")
  string(REPLACE "|" ";" _case "${_case}")
  list(GET _case 0 _name)
  list(GET _case 1 _regex)
  vtkshade_fail(OFF.${_name} STDERR "off_${_name}.off'?: .*${_regex}"
    ARGS "${_dir}/off_${_name}.off" -o "${_dir}/x.png")
endforeach ()

# --ground: the house (convex, so it cannot shadow itself) without the ground, with it, and with
# it and --shadows: the ground adds object pixels, and the shadows darken some of it.
set(_view --size 320x240 --camera 20,25,1)
vtkshade_ok(Ground.Plain ground_plain.png 320x240
  ARGS "${_dir}/house.off" -o "${_dir}/ground_plain.png" ${_view})
vtkshade_ok(Ground.NoShadows ground_noshadows.png 320x240 STDOUT "lights; ground"
  CHECK --more-object-than "${_dir}/ground_plain.png" 20
  ARGS "${_dir}/house.off" -o "${_dir}/ground_noshadows.png" ${_view} --ground)
vtkshade_ok(Ground.Shadows ground_shadows.png 320x240 STDOUT "shadows; ground.*\\(gpu"
  CHECK --more-object-than "${_dir}/ground_plain.png" 20
  --darker-than "${_dir}/ground_noshadows.png" 2
  ARGS "${_dir}/house.off" -o "${_dir}/ground_shadows.png" ${_view} --ground --shadows)
vtkshade_ok(Ground.ShadowsAO.CPU ground_shadows_ao_cpu.png 320x240
  STDOUT "shadows; AO 8 rays; ground.*\\(cpu"
  CHECK --more-object-than "${_dir}/ground_plain.png" 20
  ARGS "${_dir}/house.off" -o "${_dir}/ground_shadows_ao_cpu.png" ${_view} --ground --shadows
  --ao 8 --cpu)
set_tests_properties(vtkshade.Ground.Plain PROPERTIES FIXTURES_SETUP vtkshade_ground_plain)
set_tests_properties(vtkshade.Ground.NoShadows PROPERTIES FIXTURES_SETUP vtkshade_ground_noshadows)
foreach (_test IN ITEMS NoShadows Shadows ShadowsAO.CPU)
  set_property(TEST vtkshade.Ground.${_test} APPEND PROPERTY FIXTURES_REQUIRED
    vtkshade_ground_plain)
endforeach ()
set_property(TEST vtkshade.Ground.Shadows APPEND PROPERTY FIXTURES_REQUIRED
  vtkshade_ground_noshadows)
# The bunny on the ground at vertex frequency (the ground is a grid, so its shadows resolve).
vtkshade_ok(Ground.Bunny bunny_ground.png 320x240 STDOUT "shadows; AO 4 rays; ground"
  ARGS "${_bunny}" -o "${_dir}/bunny_ground.png" --size 320x240 --camera 0,20,1 --ground
  --shadows --ao 4 --frequency vertex)

# Bad inputs.
vtkshade_fail(MissingFile STDERR "cannot open .*No such file"
  ARGS "${_dir}/missing.ply" -o "${_dir}/x.png")
vtkshade_fail(GarbagePLY STDERR "garbage.ply" ARGS "${_dir}/garbage.ply" -o "${_dir}/x.png")
vtkshade_fail(CorruptPLY STDERR "corrupt.ply" ARGS "${_dir}/corrupt.ply" -o "${_dir}/x.png")
vtkshade_fail(TruncatedPLY STDERR "truncated.ply" ARGS "${_dir}/truncated.ply" -o "${_dir}/x.png")
vtkshade_fail(PointsOnlyPLY STDERR "no polygons" ARGS "${_dir}/points.ply" -o "${_dir}/x.png")
vtkshade_fail(PointsOnlyVTK STDERR "no polygons" ARGS "${_dir}/points.vtk" -o "${_dir}/x.png")
vtkshade_fail(EmptyOBJ STDERR "empty" ARGS "${_dir}/empty.obj" -o "${_dir}/x.png")
vtkshade_fail(GarbageOBJ STDERR "garbage.obj" ARGS "${_dir}/garbage.obj" -o "${_dir}/x.png")
vtkshade_fail(GarbageVTP STDERR "garbage.vtp" ARGS "${_dir}/garbage.vtp" -o "${_dir}/x.png")
vtkshade_fail(GarbageVTK STDERR "garbage.vtk" ARGS "${_dir}/garbage.vtk" -o "${_dir}/x.png")
vtkshade_fail(GarbageGLTF STDERR "garbage.gltf" ARGS "${_dir}/garbage.gltf" -o "${_dir}/x.png")
vtkshade_fail(ThrowingGLTF STDERR "throwing.gltf': the reader failed: .*requires objectValue"
  ARGS "${_dir}/throwing.gltf" -o "${_dir}/x.png")
vtkshade_fail(CrashingGLTF STDERR "crashing.gltf': the reader crashed"
  ARGS "${_dir}/crashing.gltf" -o "${_dir}/x.png")
# Issue 16: data sets that a reader returns with inconsistent counts or ids out of range are
# rejected before any VTK filter touches them; control bytes in a file name are escaped.
vtkshade_fail(BadPolygonCount STDERR "badcount.vtk': (polygon 1 has the point id .*, out of range|the reader crashed)"
  ARGS "${_dir}/badcount.vtk" -o "${_dir}/x.png")
vtkshade_fail(BadPolygonIds STDERR "badids.vtk': polygon 1 has the point id 999999"
  ARGS "${_dir}/badids.vtk" -o "${_dir}/x.png")
vtkshade_fail(BadGridIds STDERR "badgrid.vtk': cell 0 has the point id 7"
  ARGS "${_dir}/badgrid.vtk" -o "${_dir}/x.png")
vtkshade_fail(ShortCell STDERR "shortcell.vtk': cell 0 has 2 points where its type \\(10\\) needs 4"
  ARGS "${_dir}/shortcell.vtk" -o "${_dir}/x.png")
vtkshade_fail(ShortStrip STDERR "shortstrip.vtk': strip 0 has 1 points \\(at least 3 needed\\)"
  ARGS "${_dir}/shortstrip.vtk" -o "${_dir}/x.png")
string(ASCII 27 _esc)
vtkshade_fail(ControlBytes STDERR "ctl\\\\x1bname.vtk"
  ARGS "${_dir}/ctl${_esc}name.vtk" -o "${_dir}/x.png")
vtkshade_fail(UnknownExtension STDERR "unsupported file type '.xyz'"
  ARGS "${_dir}/mesh.xyz" -o "${_dir}/x.png")
vtkshade_fail(Directory STDERR "directory" ARGS "${_dir}" -o "${_dir}/x.png")
vtkshade_fail(NoExtent STDERR "no extent" ARGS "${_dir}/flat.obj" -o "${_dir}/x.png")
vtkshade_fail(UnwritableOutput STDERR "cannot write"
  ARGS "${_bunny}" -o "${_dir}/no/such/folder/x.png" --size 64x48 --cpu)
vtkshade_fail(UnwritableIrradiance STDERR "cannot write '.*/no/such/folder/x.vtp'"
  ARGS "${_bunny}" -o "${_dir}/x.png" --size 64x48 --cpu
  --write-irradiance "${_dir}/no/such/folder/x.vtp")

# Nonsense options.
vtkshade_fail(UnknownFlag STDERR "unknown option '--bogus'" ARGS "${_bunny}" -o x.png --bogus)
vtkshade_fail(MissingOutput STDERR "no output file" ARGS "${_bunny}")
vtkshade_fail(NoInput STDERR "no input file" ARGS -o x.png)
vtkshade_fail(TwoInputs STDERR "more than one input" ARGS "${_bunny}" "${_bunny}" -o x.png)
vtkshade_fail(BadFrequency STDERR "unknown frequency 'foo'"
  ARGS "${_bunny}" -o x.png --frequency foo)
vtkshade_fail(BadWeighting STDERR "unknown weighting" ARGS "${_bunny}" -o x.png --weighting x)
vtkshade_fail(SizeZero STDERR "--size width" ARGS "${_bunny}" -o x.png --size 0x0)
vtkshade_fail(SizeNoX STDERR "--size takes WxH" ARGS "${_bunny}" -o x.png --size 800)
vtkshade_fail(SizeFraction STDERR "--size height" ARGS "${_bunny}" -o x.png --size 80x6.5)
vtkshade_fail(BadLightNumber STDERR "bad number 'x'" ARGS "${_bunny}" -o x.png --light 1,2,x,1)
vtkshade_fail(BadLightCount STDERR "--light takes" ARGS "${_bunny}" -o x.png --light 1,2,3)
vtkshade_fail(NegativeLight STDERR "negative" ARGS "${_bunny}" -o x.png --light 1,2,3,-1)
vtkshade_fail(BadAmbient STDERR "--ambient" ARGS "${_bunny}" -o x.png --ambient 1,1)
vtkshade_fail(BadSpecular STDERR "--specular" ARGS "${_bunny}" -o x.png --specular 0.5,-2)
vtkshade_fail(BadAO STDERR "--ao" ARGS "${_bunny}" -o x.png --ao -1)
vtkshade_fail(BadCamera STDERR "--camera" ARGS "${_bunny}" -o x.png --camera 1,2,0)
vtkshade_fail(MissingValue STDERR "needs a value" ARGS "${_bunny}" -o x.png --size)
vtkshade_fail(IrradianceNoValue STDERR "--write-irradiance needs a value"
  ARGS "${_bunny}" -o x.png --write-irradiance)
