// SPDX-License-Identifier: BSD-3-Clause
// The STL and OBJ readers and writers of ebremesh, in a module of their own that ebremesh loads
// only when a file needs them: VTK's IOGeometry brings 14 more VTK libraries (rendering, imaging,
// DICOM, ...), whose loading was about 15 ms of every run of the tool, a third of its start-up.
#include "vtkAlgorithm.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSTLWriter.h"

#include <cstring>

// A new reader (input == nullptr) or writer of `path` for the extension `ext` ("stl" or "obj"),
// with the settings ebremesh uses; nullptr for another extension. The caller owns the reference.
extern "C" __attribute__((visibility("default"))) vtkAlgorithm* ebremeshGeometryIO(
  const char* ext, const char* path, vtkPolyData* input)
{
  const bool stl = std::strcmp(ext, "stl") == 0, obj = std::strcmp(ext, "obj") == 0;
  if (!input && stl)
  {
    vtkSTLReader* r = vtkSTLReader::New();
    r->SetFileName(path);
    // STL stores every triangle with its own points; the filter welds them (--keep-duplicate-points)
    r->MergingOff();
    return r;
  }
  if (!input && obj)
  {
    vtkOBJReader* r = vtkOBJReader::New();
    r->SetFileName(path);
    return r;
  }
  if (input && stl)
  {
    vtkSTLWriter* w = vtkSTLWriter::New();
    w->SetFileName(path);
    w->SetFileTypeToBinary();
    w->SetInputData(input);
    return w;
  }
  if (input && obj)
  {
    vtkOBJWriter* w = vtkOBJWriter::New();
    w->SetFileName(path);
    w->SetInputData(input);
    return w;
  }
  return nullptr;
}
