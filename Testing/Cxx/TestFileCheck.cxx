// SPDX-License-Identifier: BSD-3-Clause
// ebremesh's file checks (Applications/ebremeshFileCheck.h) against broken files. PLY: lying headers,
// truncation at every part of the file, random bytes. Every file the check accepts is then read by
// vtkPLYReader in this process, so a file that would crash the reader crashes this test; every
// valid file must be accepted.
#include "TestHarness.h"

#include "ebremeshFileCheck.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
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

int main(int argc, char* argv[])
{
  return testing_ebr::runAll(argc, argv);
}
