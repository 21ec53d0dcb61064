// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target of ebremesh's file reading: no file, in any format it reads, may crash the tool
// or the filter. The first byte picks the format (its value modulo 5: vtp, vtk, ply, stl, obj), the
// other bytes are the file. ebremesh's own readSurface() (Applications/ebremeshIO.h: the PLY and
// STL checks, VTK's readers in a child process, their warnings as failures; EBREMESH_READ_IN_PROCESS=1
// runs the readers here, so that their crashes are found) reads it; where it returns a surface of at
// most 200 cells and 400 points, vtkErrorBoundedRemesh remeshes it (few iterations), and every
// output triangle must index points that exist. A refusal is fine: what must not happen is a crash,
// a sanitizer report, a hang or an output that indexes nothing.
// EBR_FUZZ_VERBOSE=1 shows the tool's messages (silenced otherwise).
#include "ebremeshIO.h"
#include "vtkErrorBoundedRemesh.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPolyData.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace
{
// Drops VTK's messages (the filter's errors on broken surfaces are expected).
class QuietOutputWindow : public vtkOutputWindow
{
public:
  static QuietOutputWindow* New();
  vtkTypeMacro(QuietOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}

protected:
  QuietOutputWindow() = default;
};
vtkStandardNewMacro(QuietOutputWindow);

bool verbose()
{
  static const bool v = std::getenv("EBR_FUZZ_VERBOSE") != nullptr;
  return v;
}

[[noreturn]] void fail(const std::string& what)
{
  std::fprintf(stderr, "ebr file fuzz check FAILED: %s\n", what.c_str());
  std::abort();
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const char* const Formats[] = { "vtp", "vtk", "ply", "stl", "obj" };
  if (size == 0)
    return 0;
  static bool once = [] {
    if (!verbose())
    {
      vtkNew<QuietOutputWindow> quiet;
      vtkOutputWindow::SetInstance(quiet);
    }
    return true;
  }();
  (void)once;
  const std::string format = Formats[data[0] % 5];
  std::ostringstream name;
  name << (std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") << "/ebr-fuzz-file-" << getpid() << "."
       << format;
  const std::string path = name.str();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  std::streambuf* cerrBuffer = std::cerr.rdbuf();
  std::ostringstream swallowed;
  if (!verbose())
    std::cerr.rdbuf(swallowed.rdbuf());
  {
    vtkSmartPointer<vtkAlgorithm> reader;
    vtkPolyData* surface = ebremesh::readSurface(path, format, reader);
    if (verbose())
      std::fprintf(stderr, "  .%s, %zu bytes: %s\n", format.c_str(), size - 1,
        surface ? (std::to_string(surface->GetNumberOfPoints()) + " points, " +
                    std::to_string(surface->GetNumberOfCells()) + " cells")
                    .c_str()
                : "refused");
    if (surface && surface->GetNumberOfCells() <= 200 && surface->GetNumberOfPoints() <= 400)
    {
      vtkNew<vtkErrorBoundedRemesh> remesh;
      remesh->SetInputData(surface);
      remesh->SetMaximumNumberOfIterations(2000);
      remesh->SetNumberOfThreads(1);
      remesh->Update();
      vtkPolyData* out = remesh->GetOutput();
      vtkNew<vtkIdList> ids;
      auto polys = out->GetPolys();
      for (polys->InitTraversal(); polys->GetNextCell(ids);)
      {
        if (ids->GetNumberOfIds() != 3)
          fail("an output cell is not a triangle");
        for (vtkIdType k = 0; k < 3; ++k)
          if (ids->GetId(k) < 0 || ids->GetId(k) >= out->GetNumberOfPoints())
            fail("an output triangle indexes a point that does not exist");
      }
    }
  }
  std::cerr.rdbuf(cerrBuffer);
  std::remove(path.c_str());
  return 0;
}
