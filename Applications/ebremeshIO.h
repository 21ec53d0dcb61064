// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebremeshIO.h
 * @brief How ebremesh reads a surface file (readSurface()) and loads its STL/OBJ module; shared by
 *        the tool and by its file-level fuzz target (Testing/Fuzz/FuzzFiles.cxx).
 */
#ifndef ebremeshIO_h
#define ebremeshIO_h

#include "vtkAlgorithm.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <string>
#include <utility>
#include <vector>

class vtkObject;
class vtkPolyData;

namespace ebremesh
{
/// Collects error and warning messages of VTK objects instead of letting them go to the console,
/// while the log lives (it stops watching them when it goes).
struct MessageLog
{
  std::vector<std::string> Errors, Warnings;
  MessageLog() = default;
  MessageLog(const MessageLog&) = delete; // (the observers hold its address)
  MessageLog& operator=(const MessageLog&) = delete;
  ~MessageLog();
  static void callback(vtkObject*, unsigned long event, void* clientData, void* callData);
  void watch(vtkObject* o);

private:
  std::vector<std::pair<vtkWeakPointer<vtkObject>, unsigned long>> Watched; // (object, observer)
};

/// The maker of STL/OBJ readers and writers of the module ebremeshGeometryIO, or null with `why`.
using GeometryIOMaker = vtkAlgorithm* (*)(const char*, const char*, vtkPolyData*);
GeometryIOMaker geometryModule(std::string& why);

/// A reader (input null) or writer of `path` for .stl or .obj; null, with `why`, where it fails.
vtkSmartPointer<vtkAlgorithm> geometryIO(
  const std::string& ext, const std::string& path, vtkPolyData* input, std::string& why);

/// Prints that `path` cannot be read or written (`what`), with the first error of `log` if any.
void printCannot(const char* what, const std::string& path, const MessageLog& log);

/**
 * While it lives, the array and component names of `surface` are written so that VTK 9.2's XML
 * writer, which writes them unescaped, makes a readable file: & < > " ' as character entities
 * (the XML reader turns them back), and bytes that are not UTF-8, or control characters, as '?'
 * (counted in `NotUtf8Names`: those names do not come back as they were). Restores the names when it goes.
 */
class XmlSafeNames
{
public:
  explicit XmlSafeNames(vtkPolyData* surface);
  ~XmlSafeNames();
  XmlSafeNames(const XmlSafeNames&) = delete;
  XmlSafeNames& operator=(const XmlSafeNames&) = delete;
  int NotUtf8Names = 0;

private:
  struct Saved;
  std::vector<Saved> Restore; // (Saved is complete where the members are defined)
};

/**
 * Reads the surface of `path` with a reader for `format` (vtp, vtk, ply, stl, obj), made into
 * `reader`: the surface is the reader's output, so the caller keeps the reader for as long as it
 * uses the surface. Null, with the message printed ("ebremesh: cannot read PATH: why"), where the
 * surface cannot be read.
 *
 * - Legacy VTK, PLY, STL and OBJ files are checked first (ebremeshFileCheck.h): what VTK's readers
 *   would trust (counts, indices, a header's layout) is checked against the file.
 * - VTK's reader then runs in a child process, which sends the surface back as a raw binary VTK XML
 *   document (with the array and component names beside it: VTK's XML writer does not escape them),
 *   read here by a vtkXMLPolyDataReader; `reader` then holds a copy of its output. Arrays lose their
 *   information keys, and a char array comes back as signed char. A file that still crashes or
 *   aborts VTK's reader is refused ("... VTK's reader crashed on it (signal 11, ...)"); the tool
 *   goes on. Where no process can be made, the reader runs here.
 * - A reader's error or warning, or a VTK generic warning while it reads, is a failure.
 *
 * For testing and fuzzing: EBREMESH_READ_IN_PROCESS=1 runs the reader in this process (a crash of it
 * is the tool's); EBREMESH_UNCHECKED_READ=1 skips the checks (the child process alone stands
 * between a malformed file and the tool).
 */
vtkPolyData* readSurface(
  const std::string& path, const std::string& format, vtkSmartPointer<vtkAlgorithm>& reader);
} // namespace ebremesh

#endif
