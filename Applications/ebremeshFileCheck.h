// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebremeshFileCheck.h
 * @brief What ebremesh checks in a PLY, STL, OBJ or legacy VTK file before VTK's reader sees it.
 *
 * vtkPLYReader (VTK 9.2) trusts the header: a header without end_header, or a body shorter than the
 * header's element counts say, makes it assert (ASCII) or read past its buffers and corrupt the
 * heap (binary). checkPlyFile() reads the header and walks the body the way the reader will, with
 * every count checked against what the file holds, so that such a file is refused with a message
 * instead: exit 1, never a crash.
 *
 * What it checks: the magic line and the format (ascii, binary_little_endian, binary_big_endian,
 * version 1.0); every header line (element NAME COUNT with 0 <= COUNT < 2^31, property TYPE NAME
 * or property list COUNT_TYPE ITEM_TYPE NAME with the PLY types, comment, obj_info), split into
 * words as the reader does (a C string, "vertex_index" rewritten, an empty line ending the header);
 * the header's end within MaxHeaderBytes; one element per name, none but vertex and face before
 * the last of those two (the reader does not skip other rows: it reads them as vertices or faces);
 * a vertex element with x, y and z; then every row of every element: binary, that its scalars and
 * lists fit in the file; ASCII, that every value is a number, lines are at most MaxAsciiLine
 * characters (the reader's line buffer) and list counts are integers. A list count must lie in
 * [0, MaxListLength], a face's point count in [0, MaxFacePoints], a face's point ids name vertices.
 * What the reader then returns (NaN coordinates) is the filter's to check.
 */
#ifndef ebremeshFileCheck_h
#define ebremeshFileCheck_h

#include <string>

namespace ebremesh
{
constexpr long MaxHeaderBytes = 1 << 20;
constexpr int MaxAsciiLine = 4000;
constexpr long MaxListLength = 1 << 20;
/// vtkPLYReader stores a face's point count in an unsigned char: a larger face would lose points.
constexpr long MaxFacePoints = 255;

/// Empty when the file can be handed to vtkPLYReader; else what is wrong with it (one sentence,
/// without the file name).
std::string checkPlyFile(const std::string& path);

/// STL: a binary file (one that does not start with "solid") must hold the 50 bytes of each of
/// the triangles its header counts; VTK's reader returns the triangles a short file has, a part
/// of the surface read as if it were all of it. Empty when the file is fine (or ASCII), else what
/// is wrong with it.
std::string checkStlFile(const std::string& path);

/// OBJ: vtkOBJReader (VTK 9.2) does not check the indices of its elements: a face's texture
/// coordinate index past the file's `vt` lines reads past its list while the file is read, a
/// vertex or normal index past the file's makes the output index nothing or read past its arrays,
/// a `usemtl` name of more than 99 characters overruns a fixed buffer. This walks the file as the
/// reader does (its fgets lines, its sscanf patterns per element, backslash continuations) and
/// checks every index. Empty when the file is fine (or malformed in a way the reader itself
/// refuses), else what is wrong with it.
std::string checkObjFile(const std::string& path);

/// Legacy .vtk polydata files. VTK 9.2's reader trusts them: in the old layout (major version
/// below 5, or a version line that does not parse, which it takes as 0) each cell section is one
/// list of counts and ids that vtkCellArray::ImportLegacyFormat walks without a bound; counts of
/// points or values are allocated before they are read; an INFORMATION count past its keys, or 256
/// spaces after an array, make it loop (all found by the file fuzzer). This walks the whole file the
/// way the reader's tokenizer does (ebremeshLegacyVtkCheck.cxx) and checks every count against what
/// the file holds; what it cannot follow byte for byte (a `variant` array, an unknown INFORMATION
/// key) is refused too. Empty when the file can be handed to the reader (also for what is not a
/// polydata file: the reader's to refuse), else what is wrong with it.
std::string checkLegacyVtkFile(const std::string& path);
} // namespace ebremesh

#endif
