// SPDX-License-Identifier: BSD-3-Clause
// ebremesh's reading of files and the STL/OBJ module (ebremeshIO.h).
#include "ebremeshIO.h"

#include "ebremeshFileCheck.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkXMLPolyDataReader.h"

#include <dlfcn.h>
#include <iostream>
#include <unistd.h>

namespace ebremesh
{
MessageLog::~MessageLog()
{
  for (const auto& w : this->Watched)
    if (w.first)
      w.first->RemoveObserver(w.second);
}

void MessageLog::callback(vtkObject*, unsigned long event, void* clientData, void* callData)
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

void MessageLog::watch(vtkObject* o)
{
  vtkNew<vtkCallbackCommand> cb;
  cb->SetCallback(&MessageLog::callback);
  cb->SetClientData(this);
  this->Watched.emplace_back(o, o->AddObserver(vtkCommand::ErrorEvent, cb));
  this->Watched.emplace_back(o, o->AddObserver(vtkCommand::WarningEvent, cb));
}

// The maker of STL/OBJ readers and writers, from the module ebremeshGeometryIO
// (Applications/ebremeshGeometryIO.cxx), loaded on first use: the other formats' runs do not load
// VTK's IOGeometry. The module sits beside the project's library, at EBR_TOOL_TO_LIBDIR from the
// tool's own directory in the build tree and the install tree alike; it is looked for there first
// (an absolute path: under AddressSanitizer dlopen is called from the sanitizer's runtime, whose
// run path is not the tool's), then by name (the run path, LD_LIBRARY_PATH). Null, with `why`,
// where it cannot be loaded.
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

namespace
{
// Catches VTK's generic warnings while it is the output window (scoped): the legacy reader reports
// a body shorter than its counts only that way, not as a warning of the reader object.
class GenericWarningCatcher : public vtkOutputWindow
{
public:
  static GenericWarningCatcher* New();
  vtkTypeMacro(GenericWarningCatcher, vtkOutputWindow);
  void DisplayGenericWarningText(const char* text) override
  {
    std::string msg = text ? text : "";
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' '))
      msg.pop_back();
    const auto nl = msg.find_last_of('\n');
    this->Caught.push_back(nl == std::string::npos ? msg : msg.substr(nl + 1));
  }
  std::vector<std::string> Caught;

protected:
  GenericWarningCatcher() = default;
};
vtkStandardNewMacro(GenericWarningCatcher);

// A reader of VTK's own for `path`.
template <class Reader>
vtkSmartPointer<Reader> fileReader(const std::string& path)
{
  auto r = vtkSmartPointer<Reader>::New();
  r->SetFileName(path.c_str());
  return r;
}
} // namespace

void printCannot(const char* what, const std::string& path, const MessageLog& log)
{
  std::cerr << "ebremesh: cannot " << what << " " << path;
  if (!log.Errors.empty())
    std::cerr << ": " << log.Errors.front();
  else if (!log.Warnings.empty())
    std::cerr << ": " << log.Warnings.front();
  std::cerr << "\n";
}

vtkPolyData* readSurface(
  const std::string& path, const std::string& format, vtkSmartPointer<vtkAlgorithm>& reader)
{
  std::string why;
  if (format == "vtp")
    reader = fileReader<vtkXMLPolyDataReader>(path);
  else if (format == "vtk")
  {
    const std::string problem = ebremesh::checkLegacyVtkFile(path);
    if (!problem.empty())
    {
      std::cerr << "ebremesh: cannot read " << path << ": " << problem << "\n";
      return nullptr;
    }
    reader = fileReader<vtkPolyDataReader>(path);
  }
  else if (format == "ply")
  {
    // (VTK's PLY reader trusts the header: a file that lies about its counts crashes it)
    const std::string problem = ebremesh::checkPlyFile(path);
    if (!problem.empty())
    {
      std::cerr << "ebremesh: cannot read " << path << ": " << problem << "\n";
      return nullptr;
    }
    reader = fileReader<vtkPLYReader>(path);
  }
  else if (format == "stl" && !(why = ebremesh::checkStlFile(path)).empty())
  {
    std::cerr << "ebremesh: cannot read " << path << ": " << why << "\n";
    return nullptr;
  }
  else if (format == "obj" && !(why = ebremesh::checkObjFile(path)).empty())
  {
    std::cerr << "ebremesh: cannot read " << path << ": " << why << "\n";
    return nullptr;
  }
  else if (!(reader = geometryIO(format, path, nullptr, why)))
  {
    std::cerr << "ebremesh: cannot read " << path << ": " << why << "\n";
    return nullptr;
  }
  MessageLog log;
  log.watch(reader);
  {
    vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
    vtkNew<GenericWarningCatcher> catcher;
    vtkOutputWindow::SetInstance(catcher);
    reader->Update();
    vtkOutputWindow::SetInstance(previous);
    log.Warnings.insert(log.Warnings.end(), catcher->Caught.begin(), catcher->Caught.end());
  }
  vtkPolyData* input = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  // (a reader's warning is a failure too: the legacy reader only warns where a file ends before
  // the counts it announces, and returns what it had)
  if (!log.Errors.empty() || !log.Warnings.empty() || !input)
  {
    printCannot("read", path, log);
    return nullptr;
  }
  return input;
}
} // namespace ebremesh
