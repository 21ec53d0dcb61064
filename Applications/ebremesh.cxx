// SPDX-License-Identifier: BSD-3-Clause
// ebremesh: command-line front end of vtkErrorBoundedRemesh.
//
//   ebremesh INPUT OUTPUT [--min-angle DEG] [--max-error PERCENT_OF_BBOX_DIAGONAL]
//            [--max-error-abs DIST] [--stats FILE.json] [--no-simplification] [--no-coarsening]
//            [--keep-duplicate-points] [--no-input-arrays] [--threads N] [--quiet]
//
// Reads and writes .vtp, .vtk, .ply, .stl and .obj by extension. Exit codes: 0 success, 1 failure
// (unreadable input, invalid mesh, write error), 2 usage error.
#include "vtkErrorBoundedRemesh.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkPolyDataWriter.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <dlfcn.h>
#include <unistd.h>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const char* Usage =
  "usage: ebremesh INPUT OUTPUT [options]\n"
  "  Remeshes a triangle surface so that every angle is at least --min-angle while the two-sided\n"
  "  Hausdorff distance to the input stays below the error bound (certified).\n"
  "  Formats by extension: .vtp .vtk .ply .stl .obj\n"
  "options:\n"
  "  --min-angle DEG          minimal angle in degrees (default 30, range 0..59)\n"
  "  --max-error PERCENT      error bound in percent of the bounding-box diagonal (default 0.2)\n"
  "  --max-error-abs DIST     error bound as an absolute distance (overrides --max-error)\n"
  "  --stats FILE.json        write the run summary as JSON\n"
  "  --no-simplification      skip the initial simplification and the coarsening: the surface\n"
  "                           changes only around bad triangles (the final relocation keeps to\n"
  "                           the faces the angle pass changed)\n"
  "  --no-coarsening          skip the coarsening after the angle pass (more vertices, faster)\n"
  "  --keep-duplicate-points  do not weld points with identical coordinates (STL files are\n"
  "                           triangle soups: welding makes them one surface)\n"
  "  --no-input-arrays        do not carry the input's point, cell and field data to the output\n"
  "  --threads N              threads that certify the bounds (default 0: the machine's, at most\n"
  "                           2; the output does not depend on it)\n"
  "  --quiet                  print nothing but errors\n"
  "  --help                   this text\n";

std::string extensionOf(const std::string& path)
{
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos)
    return std::string();
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

// Collects error and warning messages of a VTK object instead of letting them go to the console.
struct MessageLog
{
  std::vector<std::string> Errors, Warnings;
  static void callback(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* log = static_cast<MessageLog*>(clientData);
    std::string msg = callData ? static_cast<const char*>(callData) : "";
    // VTK prefixes messages with file/line information; keep the last line
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' '))
      msg.pop_back();
    auto nl = msg.find_last_of('\n');
    if (nl != std::string::npos)
      msg = msg.substr(nl + 1);
    (event == vtkCommand::ErrorEvent ? log->Errors : log->Warnings).push_back(msg);
  }
  void watch(vtkObject* o)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(&MessageLog::callback);
    cb->SetClientData(this);
    o->AddObserver(vtkCommand::ErrorEvent, cb);
    o->AddObserver(vtkCommand::WarningEvent, cb);
  }
};

bool parseNumber(const char* s, double& out)
{
  char* end = nullptr;
  out = std::strtod(s, &end);
  return end && *end == '\0' && std::isfinite(out);
}

double fieldValue(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() > 0 ? a->GetTuple1(0) : std::nan("");
}

// The maker of STL/OBJ readers and writers, from the module ebremeshGeometryIO
// (Applications/ebremeshGeometryIO.cxx), loaded on first use: the other formats' runs do not load
// VTK's IOGeometry. The module sits beside the project's library, at EBR_TOOL_TO_LIBDIR from the
// tool's own directory in the build tree and the install tree alike; it is looked for there first
// (an absolute path: under AddressSanitizer dlopen is called from the sanitizer's runtime, whose
// run path is not the tool's), then by name (the run path, LD_LIBRARY_PATH). Null, with `why`,
// where it cannot be loaded.
using GeometryIOMaker = vtkAlgorithm* (*)(const char*, const char*, vtkPolyData*);
GeometryIOMaker geometryModule(std::string& why)
{
  static GeometryIOMaker make = nullptr;
  if (make)
    return make;
  const std::string name = EBR_GEOMETRY_IO_NAME;
  std::vector<std::string> paths;
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n > 0)
  {
    const std::string exe(self, static_cast<size_t>(n));
    const size_t slash = exe.rfind('/');
    if (slash != std::string::npos)
      paths.push_back(exe.substr(0, slash + 1) + EBR_TOOL_TO_LIBDIR + "/" + name);
  }
  paths.push_back(name);
  std::string errors;
  for (const auto& path : paths)
  {
    // (never closed: the algorithms' code lives there until the process ends)
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (module)
    {
      make = reinterpret_cast<GeometryIOMaker>(dlsym(module, "ebremeshGeometryIO"));
      if (make)
        return make;
    }
    const char* e = dlerror();
    errors += std::string(errors.empty() ? "" : "; ") + (e ? e : path + ": no symbol ebremeshGeometryIO");
  }
  why = "cannot load the STL/OBJ support module " + name + " (" + errors +
    "); it is installed beside the library libvtkErrorBoundedRemeshFilters.so";
  return nullptr;
}

// A reader (input null) or writer of `path` for .stl or .obj; null, with `why`, where it fails.
vtkSmartPointer<vtkAlgorithm> geometryIO(
  const std::string& ext, const std::string& path, vtkPolyData* input, std::string& why)
{
  vtkSmartPointer<vtkAlgorithm> a;
  if (GeometryIOMaker make = geometryModule(why))
  {
    a.TakeReference(make(ext.c_str(), path.c_str(), input));
    if (!a)
      why = "no STL/OBJ " + std::string(input ? "writer" : "reader") + " for ." + ext;
  }
  return a;
}
} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> positional;
  double minAngle = 30.0, maxErrorPercent = 0.2, maxErrorAbs = -1.0;
  std::string statsPath;
  bool quiet = false, simplify = true, coarsen = true, weld = true, arrays = true;
  double threads = 0;
  for (int i = 1; i < argc; ++i)
  {
    std::string a = argv[i];
    auto needValue = [&](double& out) {
      if (i + 1 >= argc || !parseNumber(argv[i + 1], out))
      {
        std::cerr << "ebremesh: " << a << " needs a number\n" << Usage;
        std::exit(2);
      }
      ++i;
    };
    if (a == "--help" || a == "-h")
    {
      std::cout << Usage;
      return 0;
    }
    else if (a == "--min-angle")
      needValue(minAngle);
    else if (a == "--max-error")
      needValue(maxErrorPercent);
    else if (a == "--max-error-abs")
      needValue(maxErrorAbs);
    else if (a == "--threads")
    {
      needValue(threads);
      if (!(threads >= 0 && threads <= 16 && threads == std::floor(threads)))
      {
        std::cerr << "ebremesh: --threads needs a whole number from 0 to 16\n" << Usage;
        return 2;
      }
    }
    else if (a == "--stats")
    {
      if (i + 1 >= argc)
      {
        std::cerr << "ebremesh: --stats needs a file name\n" << Usage;
        return 2;
      }
      statsPath = argv[++i];
    }
    else if (a == "--quiet")
      quiet = true;
    else if (a == "--no-simplification")
      simplify = false;
    else if (a == "--no-coarsening")
      coarsen = false;
    else if (a == "--keep-duplicate-points")
      weld = false;
    else if (a == "--no-input-arrays")
      arrays = false;
    else if (a.size() > 1 && a[0] == '-' && a[1] == '-')
    {
      std::cerr << "ebremesh: unknown option " << a << "\n" << Usage;
      return 2;
    }
    else
      positional.push_back(a);
  }
  if (positional.size() != 2)
  {
    std::cerr << "ebremesh: expected INPUT and OUTPUT\n" << Usage;
    return 2;
  }
  if (minAngle < 0 || minAngle > 59)
  {
    std::cerr << "ebremesh: --min-angle must lie in [0, 59]\n";
    return 2;
  }
  if (maxErrorAbs < 0 && !(maxErrorPercent > 0))
  {
    std::cerr << "ebremesh: --max-error must be > 0\n";
    return 2;
  }
  if (maxErrorAbs == 0)
  {
    std::cerr << "ebremesh: --max-error-abs must be > 0\n";
    return 2;
  }
  const std::string& inPath = positional[0];
  const std::string& outPath = positional[1];
  const std::string inExt = extensionOf(inPath), outExt = extensionOf(outPath);
  const std::vector<std::string> known = { "vtp", "vtk", "ply", "stl", "obj" };
  if (std::find(known.begin(), known.end(), inExt) == known.end())
  {
    std::cerr << "ebremesh: unsupported input format '." << inExt << "' (use .vtp .vtk .ply .stl .obj)\n";
    return 2;
  }
  if (std::find(known.begin(), known.end(), outExt) == known.end())
  {
    std::cerr << "ebremesh: unsupported output format '." << outExt
              << "' (use .vtp .vtk .ply .stl .obj)\n";
    return 2;
  }
  if (!std::ifstream(inPath).good())
  {
    std::cerr << "ebremesh: cannot open " << inPath << "\n";
    return 1;
  }
  // (an output that could not be written is found before the remeshing, not after it)
  std::string why;
  if ((outExt == "stl" || outExt == "obj") && !geometryModule(why))
  {
    std::cerr << "ebremesh: cannot write " << outPath << ": " << why << "\n";
    return 1;
  }

  // ---- read
  vtkSmartPointer<vtkAlgorithm> reader;
  if (inExt == "vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(inPath.c_str());
    reader = r;
  }
  else if (inExt == "vtk")
  {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(inPath.c_str());
    reader = r;
  }
  else if (inExt == "ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(inPath.c_str());
    reader = r;
  }
  else
  {
    reader = geometryIO(inExt, inPath, nullptr, why);
    if (!reader)
    {
      std::cerr << "ebremesh: cannot read " << inPath << ": " << why << "\n";
      return 1;
    }
  }
  MessageLog readLog;
  readLog.watch(reader);
  reader->Update();
  vtkPolyData* input = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!readLog.Errors.empty() || !input)
  {
    std::cerr << "ebremesh: cannot read " << inPath;
    if (!readLog.Errors.empty())
      std::cerr << ": " << readLog.Errors.front();
    std::cerr << "\n";
    return 1;
  }

  // ---- remesh
  vtkNew<vtkErrorBoundedRemesh> remesh;
  remesh->SetInputData(input);
  remesh->SetMinimumAngle(minAngle);
  if (maxErrorAbs > 0)
  {
    remesh->SetHausdorffDistanceModeToAbsolute();
    remesh->SetMaximumHausdorffDistance(maxErrorAbs);
  }
  else
  {
    remesh->SetHausdorffDistanceModeToRelative();
    remesh->SetMaximumHausdorffDistance(maxErrorPercent / 100.0);
  }
  remesh->SetInitialSimplification(simplify);
  remesh->SetCoarsening(coarsen);
  remesh->SetWeldDuplicatePoints(weld);
  remesh->SetPassInputArrays(arrays);
  remesh->SetNumberOfThreads(static_cast<int>(threads));
  MessageLog log, pipelineLog;
  log.watch(remesh);
  pipelineLog.watch(remesh->GetExecutive()); // its generic "returned failure" dump adds nothing
  remesh->Update();
  for (const auto& w : log.Warnings)
    if (!quiet)
      std::cerr << "ebremesh: warning: " << w << "\n";
  if (!log.Errors.empty())
  {
    for (const auto& e : log.Errors)
      std::cerr << "ebremesh: error: " << e << "\n";
    return 1;
  }
  vtkPolyData* output = remesh->GetOutput();

  // ---- write
  vtkSmartPointer<vtkAlgorithm> writer;
  if (outExt == "vtp")
  {
    auto w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    w->SetFileName(outPath.c_str());
    w->SetInputData(output);
    writer = w;
  }
  else if (outExt == "vtk")
  {
    auto w = vtkSmartPointer<vtkPolyDataWriter>::New();
    w->SetFileName(outPath.c_str());
    w->SetInputData(output);
    writer = w;
  }
  else if (outExt == "ply")
  {
    auto w = vtkSmartPointer<vtkPLYWriter>::New();
    w->SetFileName(outPath.c_str());
    w->SetFileTypeToBinary();
    w->SetInputData(output);
    writer = w;
  }
  else
  {
    writer = geometryIO(outExt, outPath, output, why);
    if (!writer)
    {
      std::cerr << "ebremesh: cannot write " << outPath << ": " << why << "\n";
      return 1;
    }
  }
  MessageLog writeLog;
  writeLog.watch(writer);
  writer->Update();
  if (!writeLog.Errors.empty() || !std::ifstream(outPath).good())
  {
    std::cerr << "ebremesh: cannot write " << outPath;
    if (!writeLog.Errors.empty())
      std::cerr << ": " << writeLog.Errors.front();
    std::cerr << "\n";
    return 1;
  }

  // ---- report
  struct Item
  {
    const char* Key;
    double Value;
  };
  std::vector<Item> items = {
    { "min_angle_target_deg", minAngle },
    { "error_bound_abs", fieldValue(output, "HausdorffDistanceBound") },
    { "input_vertices", fieldValue(output, "InputVertices") },
    { "input_faces", static_cast<double>(input->GetNumberOfPolys() + input->GetNumberOfStrips()) },
    { "output_vertices", fieldValue(output, "OutputVertices") },
    { "output_faces", static_cast<double>(output->GetNumberOfPolys()) },
    { "input_min_angle_deg", fieldValue(output, "InputMinimumAngle") },
    { "achieved_min_angle_deg", fieldValue(output, "AchievedMinimumAngle") },
    { "achieved_max_error_abs", fieldValue(output, "AchievedMaximumError") },
    { "faces_below_min_angle", fieldValue(output, "FacesBelowMinimumAngle") },
    { "simplification_collapses", fieldValue(output, "SimplificationCollapses") },
    { "collapses", fieldValue(output, "Collapses") },
    { "relocations", fieldValue(output, "Relocations") },
    { "splits", fieldValue(output, "Splits") },
    { "flips", fieldValue(output, "Flips") },
    { "coarsening_collapses", fieldValue(output, "CoarseningCollapses") },
    { "seconds", fieldValue(output, "ElapsedSeconds") },
    { "threads", fieldValue(output, "Threads") },
  };
  const bool reached = remesh->GetReachedMinimumAngle();
  if (!quiet)
  {
    const double bound = fieldValue(output, "HausdorffDistanceBound");
    const double err = fieldValue(output, "AchievedMaximumError");
    std::cout << "ebremesh: " << inPath << " -> " << outPath << "\n"
              << "  vertices        " << fieldValue(output, "InputVertices") << " -> "
              << fieldValue(output, "OutputVertices") << "\n"
              << "  triangles       " << output->GetNumberOfPolys() << "\n"
              << std::fixed << std::setprecision(2) << "  minimum angle   "
              << fieldValue(output, "InputMinimumAngle") << " -> "
              << fieldValue(output, "AchievedMinimumAngle") << " deg (target " << minAngle << ", "
              << (reached ? "reached" : "NOT reached") << ")\n"
              << std::scientific << std::setprecision(3) << "  max error       " << err
              << " (certified two-sided bound; limit " << bound << ")\n"
              << std::fixed << std::setprecision(2) << "  time            "
              << fieldValue(output, "ElapsedSeconds") << " s\n";
  }
  if (!statsPath.empty())
  {
    std::ofstream js(statsPath);
    if (!js)
    {
      std::cerr << "ebremesh: cannot write " << statsPath << "\n";
      return 1;
    }
    js << "{\n  \"input\": \"" << inPath << "\",\n  \"output\": \"" << outPath << "\",\n";
    js << std::setprecision(10);
    for (const auto& it : items)
    {
      js << "  \"" << it.Key << "\": ";
      if (std::isfinite(it.Value))
        js << it.Value;
      else
        js << "null";
      js << ",\n";
    }
    js << "  \"reached_min_angle\": " << (reached ? "true" : "false") << "\n}\n";
  }
  return 0;
}
