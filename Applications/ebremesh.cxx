// SPDX-License-Identifier: BSD-3-Clause
// ebremesh: command-line front end of vtkErrorBoundedRemesh.
//
//   ebremesh INPUT OUTPUT [--min-angle DEG] [--max-error PERCENT_OF_BBOX_DIAGONAL]
//            [--max-error-abs DIST] [--stats FILE.json] [--no-simplification] [--no-coarsening]
//            [--keep-duplicate-points] [--refuse-non-manifold] [--no-input-arrays] [--threads N] [--quiet]
//            [--feature-angle DEG] [--creases-from-lines] [--features-output FILE]
//
// Reads and writes .vtp, .vtk, .ply, .stl and .obj by extension. Exit codes: 0 success, 1 failure
// (unreadable input, invalid mesh, write error), 2 usage error.
//
// main: parseCommandLine and checkArguments (usage errors), checkFiles, readSurface,
// configureFilter, runFilter (the filter's warnings and errors printed), writeSurface, then
// printSummary and writeStats.
#include "ebremeshIO.h"
#include "vtkErrorBoundedRemesh.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkExecutive.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using namespace ebremesh;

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
  "  --refuse-non-manifold    fail on non-manifold input instead of remeshing it with its\n"
  "                           non-manifold edges and points kept in place\n"
  "  --no-input-arrays        do not carry the input's point, cell and field data to the output\n"
  "  --threads N              threads that certify the bounds (default 0: VTK's SMP setting,\n"
  "                           the processors this process may run on; the output does not\n"
  "                           depend on it)\n"
  "  --feature-angle DEG      keep creases: edges whose faces meet at DEG degrees or more, and\n"
  "                           the boundary; their points stay, corners stay, and the crease\n"
  "                           lines stay within the bound (default 0: off; 30 to 60 for CAD)\n"
  "  --creases-from-lines     the input's line cells mark creases (kept as with --feature-angle,\n"
  "                           alone or with it) instead of being dropped\n"
  "  --features-output FILE   write the output's crease lines (.vtp or .vtk)\n"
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

// How the tool ends (see the top of this file).
enum ExitCode
{
  Success = 0,
  Failure = 1,   ///< unreadable input, invalid mesh, write error
  UsageError = 2 ///< the command line is wrong
};

// What the command line asks for.
struct Arguments
{
  std::string InputPath, OutputPath;
  std::string InputFormat, OutputFormat; ///< the paths' extensions, in lower case
  std::string StatsPath;                 ///< empty: no JSON
  std::string FeaturesPath;              ///< empty: the crease lines are not written
  double MinAngle = 30.0;
  double MaxErrorPercent = 0.2;
  double MaxErrorAbs = -1.0; ///< negative: not given
  double Threads = 0;
  double FeatureAngle = 0;
  bool Quiet = false;
  bool Simplify = true;
  bool Coarsen = true;
  bool Weld = true;
  bool RefuseNonManifold = false;
  bool Arrays = true;
  bool CreasesFromLines = false;
};

// The options followed by a number, and the flags, with what they set.
struct NumberOption
{
  const char* Name;
  double Arguments::*Value;
};
const NumberOption NumberOptions[] = { { "--min-angle", &Arguments::MinAngle },
  { "--max-error", &Arguments::MaxErrorPercent }, { "--max-error-abs", &Arguments::MaxErrorAbs },
  { "--threads", &Arguments::Threads }, { "--feature-angle", &Arguments::FeatureAngle } };
struct FlagOption
{
  const char* Name;
  bool Arguments::*Flag;
  bool Value;
};
const FlagOption FlagOptions[] = { { "--quiet", &Arguments::Quiet, true },
  { "--no-simplification", &Arguments::Simplify, false },
  { "--no-coarsening", &Arguments::Coarsen, false },
  { "--keep-duplicate-points", &Arguments::Weld, false },
  { "--refuse-non-manifold", &Arguments::RefuseNonManifold, true },
  { "--no-input-arrays", &Arguments::Arrays, false },
  { "--creases-from-lines", &Arguments::CreasesFromLines, true } };

template <class Option, size_t N>
const Option* findOption(const Option (&options)[N], const std::string& name)
{
  for (const Option& o : options)
    if (name == o.Name)
      return &o;
  return nullptr;
}

// Reads the options and the two paths into `args`, checking each option as it comes. Returns the
// exit code where the run ends here (--help, or a usage error, printed), nothing where it goes on.
std::optional<ExitCode> parseCommandLine(int argc, char* argv[], Arguments& args)
{
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h")
    {
      std::cout << Usage;
      return Success;
    }
    if (const NumberOption* option = findOption(NumberOptions, a))
    {
      if (i + 1 >= argc || !parseNumber(argv[i + 1], args.*(option->Value)))
      {
        std::cerr << "ebremesh: " << a << " needs a number\n" << Usage;
        return UsageError;
      }
      ++i;
      if (a == "--threads" &&
        !(args.Threads >= 0 && args.Threads <= 16 && args.Threads == std::floor(args.Threads)))
      {
        std::cerr << "ebremesh: --threads needs a whole number from 0 to 16\n" << Usage;
        return UsageError;
      }
    }
    else if (const FlagOption* flag = findOption(FlagOptions, a))
      args.*(flag->Flag) = flag->Value;
    else if (a == "--stats" || a == "--features-output")
    {
      if (i + 1 >= argc)
      {
        std::cerr << "ebremesh: " << a << " needs a file name\n" << Usage;
        return UsageError;
      }
      (a == "--stats" ? args.StatsPath : args.FeaturesPath) = argv[++i];
    }
    else if (a.size() > 1 && a[0] == '-' && a[1] == '-')
    {
      std::cerr << "ebremesh: unknown option " << a << "\n" << Usage;
      return UsageError;
    }
    else
      positional.push_back(a);
  }
  if (positional.size() != 2)
  {
    std::cerr << "ebremesh: expected INPUT and OUTPUT\n" << Usage;
    return UsageError;
  }
  args.InputPath = positional[0];
  args.OutputPath = positional[1];
  return std::nullopt;
}

// Checks the values of the arguments together: the angle and the error bound in range, the formats
// known. Returns UsageError, printed, where one is not; nothing where the run goes on.
std::optional<ExitCode> checkArguments(Arguments& args)
{
  if (args.MinAngle < 0 || args.MinAngle > 59)
  {
    std::cerr << "ebremesh: --min-angle must lie in [0, 59]\n";
    return UsageError;
  }
  if (!(args.FeatureAngle >= 0 && args.FeatureAngle <= 180))
  {
    std::cerr << "ebremesh: --feature-angle must lie in [0, 180]\n";
    return UsageError;
  }
  if (!args.FeaturesPath.empty() && extensionOf(args.FeaturesPath) != "vtp" &&
    extensionOf(args.FeaturesPath) != "vtk")
  {
    std::cerr << "ebremesh: --features-output writes lines: .vtp or .vtk\n";
    return UsageError;
  }
  if (args.MaxErrorAbs < 0 && !(args.MaxErrorPercent > 0))
  {
    std::cerr << "ebremesh: --max-error must be > 0\n";
    return UsageError;
  }
  if (args.MaxErrorAbs == 0)
  {
    std::cerr << "ebremesh: --max-error-abs must be > 0\n";
    return UsageError;
  }
  args.InputFormat = extensionOf(args.InputPath);
  args.OutputFormat = extensionOf(args.OutputPath);
  const std::vector<std::string> known = { "vtp", "vtk", "ply", "stl", "obj" };
  if (std::find(known.begin(), known.end(), args.InputFormat) == known.end())
  {
    std::cerr << "ebremesh: unsupported input format '." << args.InputFormat
              << "' (use .vtp .vtk .ply .stl .obj)\n";
    return UsageError;
  }
  if (std::find(known.begin(), known.end(), args.OutputFormat) == known.end())
  {
    std::cerr << "ebremesh: unsupported output format '." << args.OutputFormat
              << "' (use .vtp .vtk .ply .stl .obj)\n";
    return UsageError;
  }
  return std::nullopt;
}

// Checks before the remeshing that the input can be opened and that the output's format can be
// written (an output that could not be written is found before the remeshing, not after it).
// False, with the message printed, where not.
bool checkFiles(const Arguments& args)
{
  if (!std::ifstream(args.InputPath).good())
  {
    std::cerr << "ebremesh: cannot open " << args.InputPath << "\n";
    return false;
  }
  std::string why;
  if ((args.OutputFormat == "stl" || args.OutputFormat == "obj") && !geometryModule(why))
  {
    std::cerr << "ebremesh: cannot write " << args.OutputPath << ": " << why << "\n";
    return false;
  }
  return true;
}

// A writer of VTK's own of `surface` to `path`.
template <class Writer>
vtkSmartPointer<Writer> fileWriter(vtkPolyData* surface, const std::string& path)
{
  auto w = vtkSmartPointer<Writer>::New();
  w->SetFileName(path.c_str());
  w->SetInputData(surface);
  return w;
}

// Sets the filter's input and properties from the arguments.
void configureFilter(vtkErrorBoundedRemesh* remesh, vtkPolyData* input, const Arguments& args)
{
  remesh->SetInputData(input);
  remesh->SetMinimumAngle(args.MinAngle);
  if (args.MaxErrorAbs > 0)
  {
    remesh->SetHausdorffDistanceModeToAbsolute();
    remesh->SetMaximumHausdorffDistance(args.MaxErrorAbs);
  }
  else
  {
    remesh->SetHausdorffDistanceModeToRelative();
    remesh->SetMaximumHausdorffDistance(args.MaxErrorPercent / 100.0);
  }
  remesh->SetInitialSimplification(args.Simplify);
  remesh->SetCoarsening(args.Coarsen);
  remesh->SetWeldDuplicatePoints(args.Weld);
  remesh->SetRefuseNonManifoldInput(args.RefuseNonManifold);
  remesh->SetPassInputArrays(args.Arrays);
  remesh->SetNumberOfThreads(static_cast<int>(args.Threads));
  remesh->SetFeatureAngle(args.FeatureAngle);
  remesh->SetCreasesFromInputLines(args.CreasesFromLines);
}

// Runs the filter and prints its warnings (unless `quiet`) and errors. False where it failed.
bool runFilter(vtkErrorBoundedRemesh* remesh, bool quiet)
{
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
    return false;
  }
  return true;
}

// Writes the remeshed surface with a writer for its format (PLY in binary). False, with the message
// printed, where it cannot be written.
bool writeSurface(vtkPolyData* output, const std::string& path, const std::string& format)
{
  std::string why;
  vtkSmartPointer<vtkAlgorithm> writer;
  if (format == "vtp")
    writer = fileWriter<vtkXMLPolyDataWriter>(output, path);
  else if (format == "vtk")
    writer = fileWriter<vtkPolyDataWriter>(output, path);
  else if (format == "ply")
  {
    auto w = vtkSmartPointer<vtkPLYWriter>::New();
    w->SetFileName(path.c_str());
    w->SetFileTypeToBinary();
    w->SetInputData(output);
    writer = w;
  }
  else if (!(writer = geometryIO(format, path, output, why)))
  {
    std::cerr << "ebremesh: cannot write " << path << ": " << why << "\n";
    return false;
  }
  std::unique_ptr<XmlSafeNames> safeNames; // (VTK's XML writer writes names unescaped)
  if (format == "vtp")
  {
    safeNames.reset(new XmlSafeNames(output));
    if (safeNames->NotUtf8Names > 0)
      std::cerr << "ebremesh: warning: " << safeNames->NotUtf8Names
                << " array name(s) are not UTF-8 text, which a .vtp file cannot hold: written with '?' for "
                   "those bytes (.vtk keeps them)\n";
  }
  MessageLog log;
  log.watch(writer);
  writer->Update();
  if (!log.Errors.empty() || !std::ifstream(path).good())
  {
    printCannot("write", path, log);
    return false;
  }
  return true;
}

// Prints the run summary: vertices, triangles, angles, error, crease edges (feature mode), time.
void printSummary(const Arguments& args, vtkPolyData* output, bool reached)
{
  const double bound = fieldValue(output, "HausdorffDistanceBound");
  const double err = fieldValue(output, "AchievedMaximumError");
  std::cout << "ebremesh: " << args.InputPath << " -> " << args.OutputPath << "\n"
            << "  vertices        " << fieldValue(output, "InputVertices") << " -> "
            << fieldValue(output, "OutputVertices") << "\n"
            << "  triangles       " << output->GetNumberOfPolys() << "\n"
            << std::fixed << std::setprecision(2) << "  minimum angle   "
            << fieldValue(output, "InputMinimumAngle") << " -> "
            << fieldValue(output, "AchievedMinimumAngle") << " deg (target " << args.MinAngle
            << ", " << (reached ? "reached" : "NOT reached") << ")\n"
            << std::scientific << std::setprecision(3) << "  max error       " << err
            << " (certified two-sided bound; limit " << bound << ")\n";
  if (args.FeatureAngle > 0 || args.CreasesFromLines)
    std::cout << std::defaultfloat << "  crease edges    " << fieldValue(output, "FeatureEdges") << " -> "
              << fieldValue(output, "OutputFeatureEdges") << "\n";
  std::cout << std::fixed << std::setprecision(2) << "  time            "
            << fieldValue(output, "ElapsedSeconds") << " s\n";
}

// One number of the stats JSON.
struct StatsItem
{
  const char* Key;
  double Value;
};

// The numbers of the stats JSON, in order.
std::vector<StatsItem> statsItems(const Arguments& args, vtkPolyData* input, vtkPolyData* output)
{
  return {
    { "min_angle_target_deg", args.MinAngle },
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
    { "non_manifold_edges", fieldValue(output, "NonManifoldEdges") },
    { "non_manifold_points", fieldValue(output, "NonManifoldPoints") },
    { "feature_angle_deg", args.FeatureAngle },
    { "creases_from_lines", args.CreasesFromLines ? 1.0 : 0.0 },
    { "feature_edges", fieldValue(output, "FeatureEdges") },
    { "output_feature_edges", fieldValue(output, "OutputFeatureEdges") },
  };
}

// Writes the run summary as JSON to args.StatsPath (numbers that are not finite as null). False,
// with the message printed, where the file cannot be written.
bool writeStats(const Arguments& args, vtkPolyData* input, vtkPolyData* output, bool reached)
{
  std::ofstream js(args.StatsPath);
  if (!js)
  {
    std::cerr << "ebremesh: cannot write " << args.StatsPath << "\n";
    return false;
  }
  js << "{\n  \"input\": \"" << args.InputPath << "\",\n  \"output\": \"" << args.OutputPath
     << "\",\n";
  js << std::setprecision(10);
  for (const auto& it : statsItems(args, input, output))
  {
    js << "  \"" << it.Key << "\": ";
    if (std::isfinite(it.Value))
      js << it.Value;
    else
      js << "null";
    js << ",\n";
  }
  js << "  \"reached_min_angle\": " << (reached ? "true" : "false") << "\n}\n";
  return true;
}
} // namespace

int main(int argc, char* argv[])
{
  Arguments args;
  if (const std::optional<ExitCode> end = parseCommandLine(argc, argv, args))
    return *end;
  if (const std::optional<ExitCode> end = checkArguments(args))
    return *end;
  if (!checkFiles(args))
    return Failure;

  vtkSmartPointer<vtkAlgorithm> reader; // (kept to the end: the input surface is its output)
  vtkPolyData* input = readSurface(args.InputPath, args.InputFormat, reader);
  if (!input)
    return Failure;
  vtkNew<vtkErrorBoundedRemesh> remesh;
  configureFilter(remesh, input, args);
  if (!runFilter(remesh, args.Quiet))
    return Failure;
  vtkPolyData* output = remesh->GetOutput();
  if (!writeSurface(output, args.OutputPath, args.OutputFormat))
    return Failure;
  if (!args.FeaturesPath.empty() &&
    !writeSurface(remesh->GetOutput(1), args.FeaturesPath, extensionOf(args.FeaturesPath)))
    return Failure;

  const bool reached = remesh->GetReachedMinimumAngle();
  if (!args.Quiet)
    printSummary(args, output, reached);
  if (!args.StatsPath.empty() && !writeStats(args, input, output, reached))
    return Failure;
  return Success;
}
