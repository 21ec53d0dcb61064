// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebremeshFileCheck.h
 * @brief What ebremesh checks in a PLY or STL file before VTK's reader sees it.
 *
 * vtkPLYReader (VTK 9.2) trusts the header: a header without end_header, or a body shorter than the
 * header's element counts say, makes it assert (ASCII) or read past its buffers and corrupt the
 * heap (binary). checkPlyFile() reads the header and walks the body the way the reader will, with
 * every count checked against what the file holds, so that such a file is refused with a message
 * instead: exit 1, never a crash.
 *
 * What it checks: the magic line and the format (ascii, binary_little_endian, binary_big_endian,
 * version 1.0); every header line (element NAME COUNT with 0 <= COUNT < 2^31, property TYPE NAME
 * or property list COUNT_TYPE ITEM_TYPE NAME with the PLY types, comment, obj_info); the header's
 * end within MaxHeaderBytes; a vertex element with x, y and z; then every row of every element:
 * binary, that its scalars and lists fit in the file; ASCII, that every value is a number, lines
 * are at most MaxAsciiLine characters (the reader's line buffer) and list counts are integers. A
 * list count must lie in [0, MaxListLength]. What the reader then returns (point ids out of range,
 * NaN coordinates) is the filter's to check.
 */
#ifndef ebremeshFileCheck_h
#define ebremeshFileCheck_h

#include <string>

namespace ebremesh
{
constexpr long MaxHeaderBytes = 1 << 20;
constexpr int MaxAsciiLine = 4000;
constexpr long MaxListLength = 1 << 20;

/// Empty when the file can be handed to vtkPLYReader; else what is wrong with it (one sentence,
/// without the file name).
std::string checkPlyFile(const std::string& path);

/// STL: a binary file (one that does not start with "solid") must hold the 50 bytes of each of
/// the triangles its header counts; VTK's reader returns the triangles a short file has, a part
/// of the surface read as if it were all of it. Empty when the file is fine (or ASCII), else what
/// is wrong with it.
std::string checkStlFile(const std::string& path);

/// Legacy .vtk files older than version 5.1 store each cell section (VERTICES, LINES, POLYGONS,
/// TRIANGLE_STRIPS) as counts and ids in one list, which VTK 9.2's vtkCellArray::ImportLegacyFormat
/// walks without a bound: a count running past the section, or a section the file does not hold,
/// makes it read past its buffer (found by the file fuzzer). This walks the header, the points
/// and the cell sections the way the reader will and checks every count. Empty when the file
/// can be handed to the reader (also for what it does not recognise: the reader's to refuse),
/// else what is wrong with it.
std::string checkLegacyVtkFile(const std::string& path);
} // namespace ebremesh

#endif
