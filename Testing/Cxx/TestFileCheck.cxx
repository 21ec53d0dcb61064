// SPDX-License-Identifier: BSD-3-Clause
// ebremesh's file checks (Applications/ebremeshFileCheck.h) against broken files. PLY and legacy VTK:
// lying headers, truncation at every part of the file, random bytes. Every file the check accepts
// is then read by VTK's reader in this process, so a file that would crash or hang the reader
// fails this test; every valid file must be accepted.
#include "TestHarness.h"

#include "ebremeshFileCheck.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyDataReader.h"
#include "vtkPolyDataWriter.h"
#include "vtkStringArray.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#ifndef EBR_TEST_DATA_DIR
#error "EBR_TEST_DATA_DIR must name Testing/Data"
#endif

namespace
{
std::string readAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

const std::string Scratch = "ebr_plycheck_case.ply";

void writeAll(const std::string& bytes)
{
  std::ofstream out(Scratch, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Checks the bytes; where accepted, VTK's reader reads them (it must not crash). Returns whether
// the check accepted them.
bool checkAndRead(const std::string& bytes)
{
  writeAll(bytes);
  const bool accepted = ebremesh::checkPlyFile(Scratch).empty();
  if (accepted)
  {
    vtkNew<vtkPLYReader> r;
    r->SetFileName(Scratch.c_str());
    r->Update();
  }
  return accepted;
}

// A copy of `base` with 1 to maxEdits edits at random places: where rng() % insertOneIn is 0 one of
// `words` is inserted, otherwise the byte there becomes byte(rng).
template <size_t W, class Byte>
std::string editedCopy(const std::string& base, std::mt19937& rng, unsigned maxEdits, unsigned insertOneIn,
  const char* const (&words)[W], Byte byte)
{
  std::string bytes = base;
  const int edits = 1 + static_cast<int>(rng() % maxEdits);
  for (int e = 0; e < edits; ++e)
  {
    const size_t at = rng() % bytes.size();
    if (rng() % insertOneIn == 0)
      bytes.insert(at, words[rng() % W]);
    else
      bytes[at] = byte(rng);
  }
  return bytes;
}

std::string asciiCopy(const std::string& binaryPath)
{
  vtkNew<vtkPLYReader> r;
  r->SetFileName(binaryPath.c_str());
  r->Update();
  vtkNew<vtkPLYWriter> w;
  w->SetInputData(r->GetOutput());
  w->SetFileTypeToASCII();
  w->SetFileName(Scratch.c_str());
  w->Write();
  return readAll(Scratch);
}

size_t headerEnd(const std::string& bytes)
{
  return bytes.find("end_header\n") + 11;
}
} // namespace

TEST_CASE(ValidFilesAreAccepted)
{
  const std::string binary = readAll(std::string(EBR_TEST_DATA_DIR) + "/spot.ply");
  CHECK(binary.size() > 1000);
  writeAll(binary);
  CHECK_MSG(ebremesh::checkPlyFile(Scratch).empty(), ebremesh::checkPlyFile(Scratch));
  const std::string ascii = asciiCopy(std::string(EBR_TEST_DATA_DIR) + "/spot.ply");
  writeAll(ascii);
  CHECK_MSG(ebremesh::checkPlyFile(Scratch).empty(), ebremesh::checkPlyFile(Scratch));
  // CRLF line ends and extra comments are still PLY
  std::string crlf;
  for (char c : ascii.substr(0, headerEnd(ascii)))
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  writeAll(crlf + ascii.substr(headerEnd(ascii)));
  CHECK_MSG(ebremesh::checkPlyFile(Scratch).empty(), ebremesh::checkPlyFile(Scratch));
}

TEST_CASE(LyingHeadersAreRefused)
{
  const std::string tri = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uchar int vertex_indices\n";
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  CHECK(checkAndRead(tri + "end_header\n" + body));
  // the case of the issue: more vertices announced than given, and no end of the header
  CHECK(!checkAndRead("ply\nformat ascii 1.0\nelement vertex 1000000\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 10\nproperty list uchar int vertex_indices\n0 0 0\n1 0 0\n"));
  CHECK(!checkAndRead(tri + "end_header\n0 0 0\n1 0 0\n"));                 // rows missing
  CHECK(!checkAndRead(tri + "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n"));   // list items missing
  CHECK(!checkAndRead(tri + "end_header\n0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));   // a coordinate missing
  CHECK(!checkAndRead(tri + "end_header\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n")); // negative count
  CHECK(!checkAndRead(tri + "end_header\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n"));  // not a number
  CHECK(!checkAndRead(tri + "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2"));    // no line end
  CHECK(!checkAndRead("ply\nformat ascii 2.0\nend_header\n"));
  CHECK(!checkAndRead("ply\nformat ascii 1.0\nelement vertex -4\nend_header\n"));
  CHECK(!checkAndRead("ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n"));
  CHECK(!checkAndRead("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n"));
  CHECK(!checkAndRead("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n0\n"));
  CHECK(!checkAndRead("ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\n"
                      "property float y\nproperty float z\nend_header\n\x01\x02\x03"));
  CHECK(!checkAndRead(""));
  CHECK(!checkAndRead("solid not a ply file\n"));
  CHECK(!checkAndRead("ply\n" + std::string(5000, 'a') + "\n"));
  // the reader's header rules: an empty line ends its header; a second element of a name hides
  // behind the first (the fuzzer's file: a vertex element without y and z, then one with them);
  // a line is a C string; only spaces, tabs and carriage returns separate words
  const std::string v3 = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + body;
  CHECK(checkAndRead("ply\nformat ascii 1.0\n" + v3 + faces));
  CHECK(!checkAndRead("ply\nformat ascii 1.0\n\n" + v3 + faces));
  CHECK(!checkAndRead("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n" + v3 + faces));
  CHECK(checkAndRead("ply\nformat ascii 1.0\n" + std::string("element vertex 3\0junk\n", 22) +
    "property float x\nproperty float y\nproperty float z\n" + faces));
  CHECK(!checkAndRead("ply\nformat ascii 1.0\nelement\vvertex 3\nproperty float x\nproperty float y\n"
                      "property float z\n" + faces));
  // the reader reads only the vertex and face rows, from where it is: another element before them
  // would be read as theirs (the fuzzer's second PLY file); after them it is never read
  CHECK(!checkAndRead("ply\nformat ascii 1.0\nelement camera 1\nproperty float k\n" + v3 + faces));
  // x, y and z each (the fuzzer's third PLY file: y, y, z)
  CHECK(!checkAndRead("ply\nformat ascii 1.0\nelement vertex 3\nproperty float y\nproperty float y\n"
                      "property float z\n" + faces));
  // a face of more than 255 points: the reader keeps its count in an unsigned char
  std::string big = "300";
  for (int k = 0; k < 300; ++k)
    big += " " + std::to_string(k % 3);
  CHECK(!checkAndRead("ply\nformat ascii 1.0\n" + v3 + "element face 1\nproperty list ushort int vertex_indices\n"
                      "end_header\n0 0 0\n1 0 0\n0 1 0\n" + big + "\n"));
  CHECK(checkAndRead("ply\nformat ascii 1.0\n" + v3 + "element face 1\nproperty list uchar int vertex_indices\n"
                     "element camera 1\nproperty float k\nend_header\n" + body + "7\n"));
  CHECK(checkAndRead("ply\nformat ascii 1.0\n" + v3 + "element face 1\nproperty list uchar int vertex_index\n"
                     "end_header\n" + body));
  CHECK(!checkAndRead("ply\nformat ascii 1.0\n" + v3 + "element face 1\nproperty list uchar int vertex_indices\n"
                      "end_header\n0 0 0\n1 0 0\n0 1 0 vertex_index\n3 0 1 2\n"));
}

TEST_CASE(TruncationsNeverCrashTheReader)
{
  for (const std::string& full : { readAll(std::string(EBR_TEST_DATA_DIR) + "/spot.ply"),
         asciiCopy(std::string(EBR_TEST_DATA_DIR) + "/spot.ply") })
  {
    const size_t body = headerEnd(full);
    int accepted = 0, tried = 0;
    // every cut inside the header, then about 400 cuts spread over the body
    for (size_t cut = 0; cut < full.size(); cut += cut < body + 64 ? 1 : full.size() / 400)
    {
      ++tried;
      accepted += checkAndRead(full.substr(0, cut)) ? 1 : 0;
    }
    CHECK_MSG(accepted == 0, "a truncated file was accepted: " + std::to_string(accepted) + " of " + std::to_string(tried));
    CHECK(tried > 400);
  }
}

TEST_CASE(RandomBytesNeverCrashTheReader)
{
  std::mt19937 rng(2026);
  for (const std::string& full : { readAll(std::string(EBR_TEST_DATA_DIR) + "/spot.ply"),
         asciiCopy(std::string(EBR_TEST_DATA_DIR) + "/spot.ply") })
  {
    const size_t body = headerEnd(full);
    int accepted = 0;
    for (int k = 0; k < 300; ++k)
    {
      std::string bytes = full;
      const int flips = 1 + static_cast<int>(rng() % 8);
      for (int f = 0; f < flips; ++f)
      {
        // half of the flips in the header or the first rows, where they change counts and types
        const size_t at = (k % 2 == 0) ? rng() % std::min(bytes.size(), body + 256) : rng() % bytes.size();
        bytes[at] = static_cast<char>(rng() & 0xff);
      }
      accepted += checkAndRead(bytes) ? 1 : 0;
    }
    CHECK(accepted < 300); // (some flips leave a valid file: a coordinate changed)
  }
  std::remove(Scratch.c_str());
}

TEST_CASE(ShortBinaryStlIsRefused)
{
  // a binary STL of n triangles: 80 bytes of header, the count, 50 bytes a triangle
  auto stl = [](uint32_t count, size_t triangles) {
    std::string b(80, 'x');
    for (int k = 0; k < 4; ++k)
      b += static_cast<char>((count >> (8 * k)) & 0xff);
    b += std::string(50 * triangles, '\0');
    return b;
  };
  auto check = [](const std::string& bytes) {
    writeAll(bytes);
    return ebremesh::checkStlFile(Scratch);
  };
  CHECK(check(stl(12, 12)).empty());
  CHECK(check(stl(12, 12) + "trailing bytes").empty()); // (some writers pad)
  CHECK(check(stl(0, 0)).empty());
  CHECK(!check(stl(12, 11)).empty());
  CHECK(!check(stl(0xffffffffu, 3)).empty());
  CHECK(!check(stl(12, 12).substr(0, 60)).empty());
  CHECK(!check("").empty());
  CHECK(check("solid ascii\nendsolid ascii\n").empty()); // (ASCII: the reader's own)
  // a binary file whose header starts with "solid", as many exporters write it
  std::string solid = stl(12, 11);
  solid.replace(0, 5, "solid");
  CHECK(!check(solid).empty());
  solid = stl(12, 12);
  solid.replace(0, 5, "solid");
  CHECK(check(solid).empty());
  std::remove(Scratch.c_str());
}

namespace
{
const std::string LegacyScratch = "ebr_vtkcheck_case.vtk";

// A small surface as VTK's legacy writer writes it: points with a METADATA block (the points'
// L2 norm range, asked for before writing), field data with a numeric and a string array, named
// components on a point array, polygons and lines, in the given version (42 or 51) and mode.
std::string legacyFile(int version, bool binary)
{
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  for (int k = 0; k < 6; ++k)
    pts->InsertNextPoint(k % 3, k / 3, 0.25 * k);
  double range[2];
  pts->GetData()->GetRange(range, -1);
  pd->SetPoints(pts);
  vtkNew<vtkCellArray> polys, lines;
  const vtkIdType tris[4][3] = { { 0, 1, 4 }, { 0, 4, 3 }, { 1, 2, 5 }, { 1, 5, 4 } };
  for (const auto& t : tris)
    polys->InsertNextCell(3, t);
  const vtkIdType seg[2] = { 0, 2 };
  lines->InsertNextCell(2, seg);
  pd->SetPolys(polys);
  pd->SetLines(lines);
  vtkNew<vtkDoubleArray> when;
  when->SetName("TimeValue");
  when->InsertNextValue(1.5);
  vtkNew<vtkStringArray> label;
  label->SetName("label with space");
  label->InsertNextValue("scan 3");
  label->InsertNextValue("");
  pd->GetFieldData()->AddArray(when);
  pd->GetFieldData()->AddArray(label);
  vtkNew<vtkFloatArray> normals;
  normals->SetName("n");
  normals->SetNumberOfComponents(2);
  normals->SetComponentName(0, "first");
  normals->SetComponentName(1, "second one");
  for (int k = 0; k < 6; ++k)
    normals->InsertNextTuple2(k, -k);
  pd->GetPointData()->AddArray(normals);
  vtkNew<vtkIntArray> id;
  id->SetName("id");
  for (int k = 0; k < 5; ++k)
    id->InsertNextValue(k);
  pd->GetCellData()->AddArray(id);
  vtkNew<vtkPolyDataWriter> w;
  w->SetInputData(pd);
  w->SetFileVersion(version);
  if (binary)
    w->SetFileTypeToBinary();
  w->SetFileName(LegacyScratch.c_str());
  w->Write();
  return readAll(LegacyScratch);
}

// Checks the bytes as a legacy file; where accepted, vtkPolyDataReader reads them.
bool checkAndReadLegacy(const std::string& bytes, std::string* problem = nullptr)
{
  std::ofstream(LegacyScratch, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  const std::string why = ebremesh::checkLegacyVtkFile(LegacyScratch);
  if (problem)
    *problem = why;
  if (why.empty())
  {
    vtkNew<vtkPolyDataReader> r;
    r->SetFileName(LegacyScratch.c_str());
    r->Update();
  }
  return why.empty();
}

std::string replaced(std::string s, const std::string& from, const std::string& to)
{
  const size_t at = s.find(from);
  if (at != std::string::npos)
    s.replace(at, from.size(), to);
  return s;
}
} // namespace

TEST_CASE(ValidLegacyFilesAreAccepted)
{
  for (int version : { 42, 51 })
    for (bool binary : { false, true })
    {
      const std::string file = legacyFile(version, binary);
      const std::string what = "version " + std::to_string(version) + (binary ? " binary" : " ASCII");
      CHECK_MSG(file.find("METADATA") != std::string::npos && file.find("FIELD") != std::string::npos,
        what + ": the writer wrote no METADATA or FIELD section; the case tests less than it says");
      std::string problem;
      CHECK_MSG(checkAndReadLegacy(file, &problem), what + ": " + problem);
      // the reader's own leniency: lower-case keywords, CRLF line ends in ASCII
      if (!binary)
      {
        std::string crlf;
        for (char c : file)
          crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        CHECK_MSG(checkAndReadLegacy(crlf, &problem), what + " CRLF: " + problem);
        CHECK_MSG(checkAndReadLegacy(replaced(replaced(file, "POLYGONS", "polygons"), "POINTS", "Points"), &problem),
          what + " lower case: " + problem);
      }
    }
}

TEST_CASE(LyingLegacyFilesAreRefused)
{
  const std::string head = "# vtk DataFile Version 4.2\ntitle\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n";
  CHECK(checkAndReadLegacy(head + "POLYGONS 1 4\n3 0 1 2\n"));
  CHECK(!checkAndReadLegacy(head + "POLYGONS 1 4\n9 0 1 2\n"));     // a count past the section
  CHECK(!checkAndReadLegacy(head + "POLYGONS 1 4\n-1 0 1 2\n"));    // a negative count
  CHECK(!checkAndReadLegacy(head + "POLYGONS 1 40\n3 0 1 2\n"));    // more integers than the file
  CHECK(!checkAndReadLegacy(head + "polygonsX 1 4\n3 0 1\n"));      // the reader's prefix match
  CHECK(!checkAndReadLegacy(head + "POLYGONS 2 4\n3 0 1 2\n"));     // fewer cells than announced
  CHECK(!checkAndReadLegacy(head + "POLYGONS 1 4\n3 0 1 2x\n"));    // partly a number
  CHECK(!checkAndReadLegacy(head + "POLYGONS 1 99999999999999999999\n"));
  // a version that does not parse is version 0 to the reader: the old cell layout
  CHECK(!checkAndReadLegacy(replaced(head, "4.2", "521") + "POLYGONS 1 4\n9 0 1 2\n"));
  CHECK(!checkAndReadLegacy(replaced(head, "ASCII", "ascii") + "POLYGONS 1 4\n9 0 1 2\n"));
  // a FIELD section before the cells is walked, not a place to stop checking
  CHECK(checkAndReadLegacy(replaced(head, "POINTS", "FIELD f 1\nw 1 2 float\n1 2\nPOINTS") + "POLYGONS 1 4\n3 0 1 2\n"));
  CHECK(!checkAndReadLegacy(replaced(head, "POINTS", "FIELD f 1\nw 1 2 float\n1 2\nPOINTS") + "POLYGONS 1 4\n9 0 1 2\n"));
  CHECK(!checkAndReadLegacy(replaced(head, "POINTS", "FIELD f 1\nw 1 2 quaternion\n1 2\nPOINTS") + "POLYGONS 1 4\n3 0 1 2\n"));
  CHECK(!checkAndReadLegacy(replaced(head, "POINTS 3", "POINTS 30000000000")));
  // METADATA: an INFORMATION count past its keys makes VTK 9.2's reader loop
  const std::string meta = "METADATA\nINFORMATION 2\nNAME L2_NORM_RANGE LOCATION vtkDataArray\nDATA 2 0 1.4\n\n";
  CHECK(checkAndReadLegacy(head + replaced(meta, "INFORMATION 2", "INFORMATION 1") + "POLYGONS 1 4\n3 0 1 2\n"));
  CHECK(!checkAndReadLegacy(head + meta + "POLYGONS 1 4\n3 0 1 2\n"));
  // the reader's lines are C strings: one that starts with a NUL byte is empty and ends a METADATA
  // block (the fuzzer's file: what followed was then read as sections)
  const std::string nul("\0\0x\n", 4);
  CHECK(!checkAndReadLegacy(head + "METADATA\nINFORMATION 0\n" + nul + "POLYGONS 1 4\n9 0 1 2\n\n"));
  // after an array, 256 spaces without a line end make the reader's blank-line skip spin
  CHECK(!checkAndReadLegacy(head + std::string(300, ' ') + "POLYGONS 1 4\n3 0 1 2\n"));
  CHECK(checkAndReadLegacy(head + std::string(100, ' ') + "\nPOLYGONS 1 4\n3 0 1 2\n"));
}

TEST_CASE(BrokenLegacyFilesNeverCrashTheReader)
{
  std::mt19937 rng(2027);
  const char* words[] = { "POLYGONS 1 4\n", "FIELD f 1\n", "METADATA\n", "INFORMATION 3\n", "\n\n", "LINES 0 0\n",
    "4.2", "BINARY", "vtkIdType", "string", " 2147483647 ", " -1 " };
  for (int version : { 42, 51 })
    for (bool binary : { false, true })
    {
      const std::string full = legacyFile(version, binary);
      int accepted = 0;
      for (size_t cut = 0; cut < full.size(); cut += 1 + full.size() / 300)
        checkAndReadLegacy(full.substr(0, cut));
      for (int k = 0; k < 400; ++k)
        accepted += checkAndReadLegacy(editedCopy(full, rng, 6, 3, words,
                      [](std::mt19937& r) { return static_cast<char>(r() & 0xff); }))
          ? 1
          : 0;
      CHECK(accepted < 400);
    }
  std::remove(LegacyScratch.c_str());
}

namespace
{
// Checks the bytes as an OBJ file; where accepted, vtkOBJReader reads them.
bool checkAndReadObj(const std::string& bytes, std::string* problem = nullptr)
{
  const std::string path = "ebr_objcheck_case.obj";
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  const std::string why = ebremesh::checkObjFile(path);
  if (problem)
    *problem = why;
  if (why.empty())
  {
    vtkNew<vtkOBJReader> r;
    r->SetFileName(path.c_str());
    r->Update();
  }
  std::remove(path.c_str());
  return why.empty();
}

// Two triangles with texture coordinates and normals that differ from the vertices' numbering
// (the reader's path that duplicates vertices), a material, a continued face and relative indices.
const std::string ObjFile = "# a test\nmtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                            "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nvn 0 0 -1\nusemtl skin\n"
                            "f 1/3/2 2/2/1 3/1/1\nf -4//-1 \\\n-2//2 -1//1\nl 1/1 3\np 2\n";
} // namespace

TEST_CASE(ObjIndicesAreChecked)
{
  std::string problem;
  CHECK_MSG(checkAndReadObj(ObjFile, &problem), problem);
  CHECK_MSG(checkAndReadObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", &problem), problem);
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  CHECK(!checkAndReadObj(tri + "f 1/4 2 3\n"));     // a texture coordinate without vt (the fuzzer's file)
  CHECK(!checkAndReadObj(tri + "vt 0 0\nf 1/1 2/2 3/1\n"));
  CHECK(!checkAndReadObj(tri + "vt 0 0\nf 1/-2 2/1 3/1\n"));
  CHECK(!checkAndReadObj(tri + "vn 0 0 1\nf 1//1 2//2 3//1\n"));
  CHECK(!checkAndReadObj(tri + "f 1 2 4\n"));       // a vertex past the file's
  CHECK(!checkAndReadObj(tri + "f 0 1 2\n"));
  CHECK(!checkAndReadObj(tri + "f -4 -2 -1\n"));
  CHECK(!checkAndReadObj(tri + "l 1 7\n"));
  CHECK(!checkAndReadObj(tri + "usemtl " + std::string(150, 'm') + "\nf 1 2 3\n"));
  CHECK(!checkAndReadObj(tri + "f 1 2 3\n" + std::string("v 0 0\0 0\n", 9)));
  CHECK(checkAndReadObj(tri + "usemtl " + std::string(99, 'm') + "\nf 1 2 3\n"));
}

TEST_CASE(BrokenObjFilesNeverCrashTheReader)
{
  std::mt19937 rng(2028);
  const char* words[] = { "f ", "/", "//", "-", "9", "vt 1 1\n", "vn 0 0 1\n", "\\\n", "usemtl x\n", "\n" };
  int accepted = 0;
  for (int k = 0; k < 1500; ++k)
    accepted += checkAndReadObj(editedCopy(ObjFile, rng, 5, 2, words,
                  [](std::mt19937& r) { return "0123456789/- \nfvtl"[r() % 19]; }))
      ? 1
      : 0;
  CHECK(accepted > 0 && accepted < 1500);
}

int main(int argc, char* argv[])
{
  return testing_ebr::runAll(argc, argv);
}
