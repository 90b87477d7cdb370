// SPDX-License-Identifier: BSD-3-Clause
// vtkshade's check of what a reader returns, before any VTK filter touches it: stock VTK
// filters index points and attribute arrays with the ids and counts they find, unchecked, so a
// corrupt file whose reader "succeeds" (a legacy VTK file with a wrong polygon count, an XML file
// with short arrays) would crash them.
#ifndef vtkshadeValidate_h
#define vtkshadeValidate_h

#include <string>

class vtkDataObject;

namespace vtkshade
{

/**
 * Why `data` cannot be used safely (an empty string when it can):
 * - cell arrays consistent (offsets start at 0, never decrease, end at the connectivity's size);
 * - every point id of every cell in [0, number of points); poly data cells of at least 1
 *   (vertex), 2 (line) or 3 (polygon, strip) points;
 * - an unstructured grid has one cell type per cell, each a type VTK's linear or quadratic
 *   cells name with the number of points that type has, and its polyhedron face streams stay in
 *   their array with ids in range;
 * - a structured or rectilinear grid has the points (coordinates) its dimensions say;
 * - every point (cell) attribute array has at least one tuple per point (cell).
 * Composite data sets: every leaf. Other data objects: no problem (the caller rejects them).
 */
std::string DataSetProblem(vtkDataObject* data);

/// Throws Fail(what + ": " + problem) when DataSetProblem(data) finds one.
void ValidateDataSet(vtkDataObject* data, const std::string& what);

} // namespace vtkshade

#endif
