# Writes the test inputs of vtkshade into DIR (cmake -DDIR=... -P MakeInputs.cmake): small valid
# meshes in every text format the tool reads, and the corrupt and degenerate files of the
# bad-input tests. Nothing binary is committed.
if (NOT DIR)
  message(FATAL_ERROR "MakeInputs.cmake: set -DDIR=<output folder>")
endif ()
file(MAKE_DIRECTORY "${DIR}")

# A tetrahedron in each format.
file(WRITE "${DIR}/tet.obj" "# tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
  "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
file(WRITE "${DIR}/tet.stl" "solid tet\n"
  " facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n   vertex 1 0 0\n"
  "  endloop\n endfacet\n"
  " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 0 1\n"
  "  endloop\n endfacet\n"
  " facet normal -1 0 0\n  outer loop\n   vertex 0 0 0\n   vertex 0 0 1\n   vertex 0 1 0\n"
  "  endloop\n endfacet\n"
  " facet normal 1 1 1\n  outer loop\n   vertex 1 0 0\n   vertex 0 1 0\n   vertex 0 0 1\n"
  "  endloop\n endfacet\n"
  "endsolid tet\n")
file(WRITE "${DIR}/tet.vtk" "# vtk DataFile Version 3.0\ntetrahedron\nASCII\nDATASET POLYDATA\n"
  "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 4 16\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
# An unstructured grid (one tetra cell): its surface is extracted with vtkGeometryFilter.
file(WRITE "${DIR}/tetgrid.vtk" "# vtk DataFile Version 3.0\ntetra cell\nASCII\n"
  "DATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\n"
  "CELL_TYPES 1\n10\n")
file(WRITE "${DIR}/tet.vtp" "<?xml version=\"1.0\"?>\n"
  "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
  "<Piece NumberOfPoints=\"4\" NumberOfPolys=\"4\">\n"
  "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
  "0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n"
  "<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">"
  "0 2 1 0 1 3 0 3 2 1 2 3</DataArray>\n"
  "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3 6 9 12</DataArray></Polys>\n"
  "</Piece>\n</PolyData>\n</VTKFile>\n")
# glTF with its buffer embedded (4 float32 vec3 positions, then 12 uint16 indices).
file(WRITE "${DIR}/tet.gltf" "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,"
  "\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],"
  "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1}]}],"
  "\"buffers\":[{\"byteLength\":72,\"uri\":\"data:application/octet-stream;base64,"
  "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAACAAEAAAABAAMAAAADAAIAAQACAAMA"
  "\"}],\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":48},"
  "{\"buffer\":0,\"byteOffset\":48,\"byteLength\":24}],"
  "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\","
  "\"min\":[0,0,0],\"max\":[1,1,1]},"
  "{\"bufferView\":1,\"componentType\":5123,\"count\":12,\"type\":\"SCALAR\"}]}\n")

# The same glTF with an upper-case extension (matched case-insensitively all the way to the reader).
file(READ "${DIR}/tet.gltf" _gltf)
file(WRITE "${DIR}/tet_upper.GLTF" "${_gltf}")

# Bad inputs.
# Issue 16: a legacy file whose polygon count and sizes disagree with its ids (the reader accepts
# it; the ids were triangulated unchecked and crashed vtkshade), one whose ids are out of range,
# and a grid whose cell types are fewer than its cells.
# (badcount: the second polygon claims 7 ids where the file has 3 left, so the reader takes ids
# from past its buffer.)
file(WRITE "${DIR}/badcount.vtk" "# vtk DataFile Version 3.0\nbad count\nASCII\nDATASET POLYDATA\n"
  "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 2 8\n3 0 2 1\n7 0 1 3\n")
file(WRITE "${DIR}/badids.vtk" "# vtk DataFile Version 3.0\nbad ids\nASCII\nDATASET POLYDATA\n"
  "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 2 8\n3 0 2 1\n3 0 1 999999\n")
file(WRITE "${DIR}/badgrid.vtk" "# vtk DataFile Version 3.0\nbad grid\nASCII\n"
  "DATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 7\n"
  "CELL_TYPES 1\n10\n")
# Found by fuzz-replay-readers: a cell with fewer points than its type has (a "tetra" of 2
# points crashed vtkGeometryFilter) and a strip of 1 point (crashed vtkTriangleFilter).
file(WRITE "${DIR}/shortcell.vtk" "# vtk DataFile Version 3.0\nshort cell\nASCII\n"
  "DATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 3\n2 0 1\n"
  "CELL_TYPES 1\n10\n")
file(WRITE "${DIR}/shortstrip.vtk" "# vtk DataFile Version 3.0\nshort strip\nASCII\n"
  "DATASET POLYDATA\nPOINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 1 4\n3 0 1 2\n"
  "TRIANGLE_STRIPS 1 2\n1 3\n")
# A file name with a control byte (ESC) in it: the error line shows it escaped.
string(ASCII 27 _esc)
file(WRITE "${DIR}/ctl${_esc}name.vtk" "not a legacy VTK file\n")
file(WRITE "${DIR}/garbage.ply" "this is not a PLY file\n%%% just some garbage\n")
# A valid header followed by a body that is not numbers.
file(WRITE "${DIR}/corrupt.ply" "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
  "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
  "end_header\n0 0 0\nbanana 1 0\n")
# A header that promises more data than the binary body has.
file(WRITE "${DIR}/truncated.ply" "ply\nformat binary_little_endian 1.0\nelement vertex 1000\n"
  "property float x\nproperty float y\nproperty float z\nelement face 1000\n"
  "property list uchar int vertex_indices\nend_header\nxyz")
# Only vertices, no faces.
file(WRITE "${DIR}/points.ply" "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
  "property float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n")
file(WRITE "${DIR}/points.vtk" "# vtk DataFile Version 3.0\npoints\nASCII\nDATASET POLYDATA\n"
  "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nVERTICES 1 4\n3 0 1 2\n")
file(WRITE "${DIR}/empty.obj" "")
file(WRITE "${DIR}/garbage.obj" "hello world\nthis is not an OBJ file\n")
file(WRITE "${DIR}/garbage.vtp" "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\">\n<broken")
file(WRITE "${DIR}/garbage.vtk" "not a legacy VTK file\n")
file(WRITE "${DIR}/garbage.gltf" "{ \"asset\": not json")
# Valid JSON that vtkGLTFDocumentLoader mishandles: jsoncpp throws from a node that is not an
# object (std::terminate unless caught), and an attributes value that is not an object crashes it.
file(WRITE "${DIR}/throwing.gltf" "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[5]}")
file(WRITE "${DIR}/crashing.gltf"
  "{\"asset\":{\"version\":\"2.0\"},\"meshes\":[{\"primitives\":[{\"attributes\":5}]}]}")
file(WRITE "${DIR}/mesh.xyz" "1 2 3\n")
# All points the same: faces, but no extent.
file(WRITE "${DIR}/flat.obj" "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n")

# OFF (vtkshadeOFF): a house, a box with a pyramid roof (convex: it cannot shadow itself, so
# what --shadows darkens is the ground), in quads and triangles, with whole-line and trailing
# comments, blank lines and several number formats (a denormal, a hexadecimal float).
set(_house_vertices "-1 0 -1\n1 0 -1\n1.0e0 0 1\n-1 0 1\n-1 1.5 -1\n"
  "+1 1.5 -1\n1 0x1.8p0 1\n-1 1.5 1\n4.9406564584124654e-324 2.5 .0\n")
set(_house_faces "4 0 1 2 3\n4 0 4 5 1\n4 1 5 6 2\n4 2 6 7 3\n4 3 7 4 0\n"
  "3 4 8 5\n3 5 8 6\n3 6 8 7\n3 7 8 4\n")
string(REPLACE "-1 0 -1\n" "-1 0 -1   # a trailing comment\n" _commented "${_house_vertices}")
file(WRITE "${DIR}/house.off" "# a house: quads and triangles\nOFF\n\n# vertices faces edges\n"
  "9 9 16\n\n" ${_commented} "\n# faces\n" ${_house_faces} "# the end\n")
# COFF: colours after the vertex coordinates and after the face indices; the counts on the
# keyword's line, without the edges.
string(REGEX REPLACE "([^\n]*)\n" "\\1 0.5 0.5 0.5 1\n" _colour_vertices "${_house_vertices}")
string(REGEX REPLACE "([^\n]*)\n" "\\1 255 0 0\n" _colour_faces "${_house_faces}")
file(WRITE "${DIR}/house_colour.off" "COFF 9 9\n" ${_colour_vertices} ${_colour_faces})
# ModelNet's header: the counts glued to the keyword; the extension in capitals.
file(WRITE "${DIR}/house_modelnet.OFF" "OFF9 9 0\n" ${_house_vertices} ${_house_faces})

# Malformed OFF files.
set(_tri "0 0 0\n1 0 0\n0 1 0\n")
file(WRITE "${DIR}/off_nocounts.off" "OFF\n# no counts\n\n")
file(WRITE "${DIR}/off_onecount.off" "OFF\n3\n${_tri}3 0 1 2\n")
file(WRITE "${DIR}/off_negative.off" "OFF\n-3 1 0\n${_tri}3 0 1 2\n")
file(WRITE "${DIR}/off_fraction.off" "OFF\n3 1.5 0\n${_tri}3 0 1 2\n")
file(WRITE "${DIR}/off_wordcount.off" "OFF\nthree 1 0\n${_tri}3 0 1 2\n")
file(WRITE "${DIR}/off_range.off" "OFF\n3 1 0\n${_tri}3 0 1 7\n")
file(WRITE "${DIR}/off_truncated_vertices.off" "OFF\n4 1 0\n0 0 0\n1 0 0\n")
file(WRITE "${DIR}/off_truncated_faces.off" "OFF\n3 2 0\n${_tri}3 0 1 2\n")
file(WRITE "${DIR}/off_short_face.off" "OFF\n3 1 0\n${_tri}4 0 1 2\n")
file(WRITE "${DIR}/off_twogon.off" "OFF\n3 1 0\n${_tri}2 0 1\n")
file(WRITE "${DIR}/off_nan.off" "OFF\n3 1 0\n0 0 0\n1 banana 0\n0 1 0\n3 0 1 2\n")
file(WRITE "${DIR}/off_overflow.off" "OFF\n3 1 0\n0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n")
file(WRITE "${DIR}/off_garbage.off" "this is not an OFF file\n")
file(WRITE "${DIR}/off_binary.off" "OFF BINARY\n\\0\\0\\0\\3")
file(WRITE "${DIR}/off_4d.off" "4OFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n")
