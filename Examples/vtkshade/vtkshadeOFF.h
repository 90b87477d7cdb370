// SPDX-License-Identifier: BSD-3-Clause
// vtkshade's OFF reader (VTK 9.1 has none): ASCII OFF as CGAL, Geomview and the Princeton and
// ModelNet benchmarks write it.
#ifndef vtkshadeOFF_h
#define vtkshadeOFF_h

#include "vtkSmartPointer.h"

#include <istream>
#include <string>

class vtkPolyData;

namespace vtkshade
{

/// Reads an ASCII OFF file as points (double) and polygons of any size (not triangulated).
///
/// - Header: an optional keyword (`OFF`, `COFF`, `NOFF`, `STOFF`: any of ST, C, N before `OFF`),
///   then the counts `vertices faces [edges]`, on the keyword's line (also glued to it,
///   `OFF490 518 0`, as ModelNet writes it) or on the next line; edges are ignored.
/// - One vertex per line (x y z; what follows, colours or normals, is ignored), then one face per
///   line (n i1 ... in with n >= 3 and 0 <= i < vertices; a colour after the indices is ignored).
/// - `#` starts a comment (whole line or trailing); blank lines are skipped; lines after the last
///   face are ignored. Coordinates are any finite number strtod reads (denormals included).
///
/// Throws Fail("cannot read 'path': line N: ...") for a malformed file: missing, negative or
/// non-integer counts, non-numbers, fewer vertices or faces than declared, a face with fewer
/// than 3 vertices or an index out of range, non-finite coordinates, binary OFF, 4OFF and nOFF.
vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& path);

/// The same from a stream; what ("cannot read 'path'") starts the error messages.
vtkSmartPointer<vtkPolyData> ReadOFF(std::istream& in, const std::string& what);

} // namespace vtkshade

#endif
