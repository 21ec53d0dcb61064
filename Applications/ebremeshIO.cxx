// SPDX-License-Identifier: BSD-3-Clause
// ebremesh's reading of files and the STL/OBJ module (ebremeshIO.h).
#include "ebremeshIO.h"

#include "ebremeshFileCheck.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkTrivialProducer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <fcntl.h>
#include <iostream>
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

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

// Runs `reader` and returns its surface, or null with `problem`: a reader's error or warning, or a
// VTK generic warning while it reads, is a failure (the legacy reader only warns where a file ends
// before the counts it announces, and returns what it had).
vtkPolyData* updateReader(vtkAlgorithm* reader, std::string& problem)
{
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
  if (!log.Errors.empty() || !log.Warnings.empty() || !input)
  {
    problem = !log.Errors.empty() ? log.Errors.front()
      : !log.Warnings.empty()     ? log.Warnings.front()
                                  : "the reader gave no surface";
    return nullptr;
  }
  return input;
}

// Runs `reader` in this process; null, with the message printed, where it fails.
vtkPolyData* readHere(const std::string& path, vtkAlgorithm* reader)
{
  std::string problem;
  vtkPolyData* input = updateReader(reader, problem);
  if (!input)
    std::cerr << "ebremesh: cannot read " << path << ": " << problem << "\n";
  return input;
}

// True if the environment variable `name` is set to something other than "" or "0": the testing
// switches EBREMESH_READ_IN_PROCESS (VTK's readers in the tool's own process, for exploratory
// fuzzing: a reader's crash is then a crash the fuzzer reports, and shows what the checks still
// miss) and EBREMESH_UNCHECKED_READ (no checks before the reader).
bool environmentSwitch(const char* name)
{
  const char* v = std::getenv(name);
  return v && *v && std::string(v) != "0";
}

bool writeAll(int fd, const char* data, size_t n)
{
  while (n > 0)
  {
    const ssize_t k = write(fd, data, n);
    if (k < 0 && errno == EINTR)
      continue;
    if (k <= 0)
      return false;
    data += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

// What the reading process sends back: one status byte ('S' a surface follows: the table of its
// array names (surfaceNames()), then a VTK XML PolyData document, raw appended data; 'F' a message
// why the file was refused), the payload's length as 8 bytes, the payload.
void sendFromChild(int fd, char status, const std::string& payload, const std::string& more = {})
{
  const uint64_t n = payload.size() + more.size();
  char head[9];
  head[0] = status;
  std::memcpy(head + 1, &n, sizeof(n));
  if (writeAll(fd, head, sizeof(head)) && writeAll(fd, payload.data(), payload.size()))
    writeAll(fd, more.data(), more.size());
}

// Every array of a surface, in one order: the points', then the point, cell and field data's.
template <class Visit>
void forEachArray(vtkPolyData* pd, Visit visit)
{
  if (pd->GetPoints() && pd->GetPoints()->GetData())
    visit(pd->GetPoints()->GetData());
  for (vtkFieldData* fd : { static_cast<vtkFieldData*>(pd->GetPointData()),
         static_cast<vtkFieldData*>(pd->GetCellData()), pd->GetFieldData() })
    for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
      if (vtkAbstractArray* a = fd->GetAbstractArray(i))
        visit(a);
}

void appendU64(std::string& out, uint64_t v)
{
  out.append(reinterpret_cast<const char*>(&v), sizeof(v));
}

void appendName(std::string& out, const char* name)
{
  out.push_back(name ? 1 : 0);
  const size_t n = name ? std::strlen(name) : 0;
  appendU64(out, n);
  out.append(name ? name : "", n);
}

bool takeU64(const char*& p, const char* end, uint64_t& v)
{
  if (end - p < static_cast<std::ptrdiff_t>(sizeof(v)))
    return false;
  std::memcpy(&v, p, sizeof(v));
  p += sizeof(v);
  return true;
}

bool takeName(const char*& p, const char* end, bool& has, std::string& name)
{
  uint64_t n = 0;
  if (p == end)
    return false;
  has = *p++ != 0;
  if (!takeU64(p, end, n) || static_cast<uint64_t>(end - p) < n)
    return false;
  name.assign(p, static_cast<size_t>(n));
  p += n;
  return true;
}

// The array and component names go beside the document, not in it: VTK 9.2's XML writer writes
// them unescaped, so a name with & " < or bytes that are not UTF-8 (valid in a legacy or PLY file)
// made the document unreadable, and a name could write XML of its own. In the document the arrays
// are a0, a1, ... (so also no two of one name) and named components c0, c1, ...; arrays lose their
// information keys. Returns the table of the names the surface had, in forEachArray()'s order.
std::string surfaceNames(vtkPolyData* pd)
{
  std::string table;
  int next = 0;
  forEachArray(pd, [&](vtkAbstractArray* a) {
    appendName(table, a->GetName());
    a->SetName(("a" + std::to_string(next++)).c_str());
    const int components = a->HasAComponentName() ? a->GetNumberOfComponents() : 0;
    appendU64(table, static_cast<uint64_t>(components));
    for (int k = 0; k < components; ++k)
    {
      appendName(table, a->GetComponentName(k));
      if (a->GetComponentName(k))
        a->SetComponentName(k, ("c" + std::to_string(k)).c_str());
    }
    if (a->HasInformation())
      a->GetInformation()->Clear();
  });
  return table;
}

// Gives the arrays of `pd`, read from the document, the names of the table at p; false where the
// table does not fit the surface.
bool restoreNames(vtkPolyData* pd, const char*& p, const char* end)
{
  bool ok = true;
  int next = 0;
  forEachArray(pd, [&](vtkAbstractArray* a) {
    bool has = false;
    std::string name;
    uint64_t components = 0;
    const std::string expected = "a" + std::to_string(next++);
    if (!ok || !takeName(p, end, has, name) || !a->GetName() || expected != a->GetName() ||
      !takeU64(p, end, components) || (components && components != static_cast<uint64_t>(a->GetNumberOfComponents())))
    {
      ok = false;
      return;
    }
    a->SetName(has ? name.c_str() : nullptr);
    for (uint64_t k = 0; k < components && ok; ++k)
    {
      ok = takeName(p, end, has, name);
      if (ok && has)
        a->SetComponentName(static_cast<vtkIdType>(k), name.c_str());
    }
  });
  return ok && p == end;
}

// The reading process: runs `reader`, sends its surface or the problem, and ends without running
// the tool's exit handlers.
[[noreturn]] void readAndSend(vtkAlgorithm* reader, int fd, pid_t tool)
{
#ifdef __linux__
  prctl(PR_SET_PDEATHSIG, SIGKILL); // (it goes when the tool goes, by an abort too)
  if (getppid() != tool)
    _exit(1); // (the tool went before the line above)
#endif
  for (int sig : { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT })
    std::signal(sig, SIG_DFL); // (a crash ends it; the tool reports it)
  const rlimit noCore = { 0, 0 };
  setrlimit(RLIMIT_CORE, &noCore); // (a crash here is a refusal, not a core file)
  try
  {
    std::string problem;
    vtkPolyData* surface = updateReader(reader, problem);
    if (!surface)
    {
      sendFromChild(fd, 'F', problem);
      _exit(0);
    }
    const std::string names = surfaceNames(surface);
    vtkNew<vtkXMLPolyDataWriter> writer;
    MessageLog log;
    log.watch(writer);
    writer->SetInputData(surface);
    writer->WriteToOutputStringOn();
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    writer->SetHeaderTypeToUInt64();
    if (!writer->Write() || !log.Errors.empty())
      sendFromChild(fd, 'F',
        "what VTK's reader made of it cannot be passed on" +
          (log.Errors.empty() ? std::string() : " (" + log.Errors.front() + ")"));
    else
    {
      std::string head;
      appendU64(head, names.size());
      sendFromChild(fd, 'S', head + names, writer->GetOutputString());
    }
  }
  catch (const std::exception& e)
  {
    sendFromChild(fd, 'F', std::string("VTK's reader failed on it: ") + e.what());
  }
  catch (...)
  {
    sendFromChild(fd, 'F', "VTK's reader failed on it (an exception)");
  }
  _exit(0);
}

// Why the reading process ended without sending a surface or a refusal (`status` from waitpid;
// `reaped` false where there was none to wait for).
std::string describeEnd(int status, bool reaped)
{
  if (reaped && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
    return "its reading process was killed (signal 9: out of memory, or from outside)";
  std::string why = "the file is malformed in a way ebremesh's checks do not catch: ";
  if (reaped && WIFSIGNALED(status))
  {
    const char* name = strsignal(WTERMSIG(status));
    return why + "VTK's reader crashed on it (signal " + std::to_string(WTERMSIG(status)) +
      (name ? std::string(", ") + name : std::string()) + ")";
  }
  if (reaped && WIFEXITED(status))
    return why + "VTK's reader ended its process (exit code " + std::to_string(WEXITSTATUS(status)) + ")";
  return why + "VTK's reader did not finish";
}

// Runs `reader` in a child process and takes its surface over into an XML reader made `reader`:
// a file that crashes or aborts VTK's reader in a way the checks do not foresee is then refused
// with a message, not a crash of the tool. The surface comes back bit for bit (raw binary arrays).
vtkPolyData* readInChildProcess(const std::string& path, vtkSmartPointer<vtkAlgorithm>& reader)
{
  int fds[2];
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t tool = getpid();
  pid_t pid = -1;
#ifdef __linux__
  const int piped = pipe2(fds, O_CLOEXEC);
#else
  const int piped = pipe(fds);
#endif
  if (piped == 0)
  {
    pid = fork();
    if (pid < 0)
    {
      close(fds[0]);
      close(fds[1]);
    }
  }
  if (pid < 0) // (no process to spare: read here)
    return readHere(path, reader);
  if (pid == 0)
  {
    close(fds[0]);
    readAndSend(reader, fds[1], tool);
  }
  close(fds[1]);
  std::string message;
  {
    char buffer[1 << 16];
    for (;;)
    {
      const ssize_t k = read(fds[0], buffer, sizeof(buffer));
      if (k < 0 && errno == EINTR)
        continue;
      if (k <= 0)
        break;
      const bool headerDone = message.size() >= 9;
      message.append(buffer, static_cast<size_t>(k));
      if (!headerDone && message.size() >= 9)
      {
        uint64_t announced = 0;
        std::memcpy(&announced, message.data() + 1, sizeof(announced));
        try
        {
          if (announced < (uint64_t(1) << 36))
            message.reserve(9 + announced); // (no doubling of a large surface on its way in)
        }
        catch (const std::bad_alloc&)
        {
        }
      }
    }
    close(fds[0]);
  }
  int status = 0;
  pid_t waited;
  while ((waited = waitpid(pid, &status, 0)) < 0 && errno == EINTR)
  {
  }
  uint64_t n = 0;
  if (message.size() >= 9)
    std::memcpy(&n, message.data() + 1, sizeof(n));
  if (message.size() < 9 || message.size() - 9 != n || (message[0] != 'S' && message[0] != 'F'))
  {
    std::cerr << "ebremesh: cannot read " << path << ": " << describeEnd(status, waited == pid) << "\n";
    return nullptr;
  }
  if (message[0] == 'F')
  {
    std::cerr << "ebremesh: cannot read " << path << ": " << message.substr(9) << "\n";
    return nullptr;
  }
  uint64_t tableSize = 0;
  const char* at = message.data() + 9;
  const char* const end = message.data() + message.size();
  if (!takeU64(at, end, tableSize) || static_cast<uint64_t>(end - at) < tableSize)
  {
    std::cerr << "ebremesh: cannot read " << path << ": its reading process sent no surface\n";
    return nullptr;
  }
  const std::string names(at, static_cast<size_t>(tableSize));
  auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  xml->ReadFromInputStringOn();
  message.erase(0, static_cast<size_t>(at - message.data()) + names.size());
  xml->SetInputString(message); // (a copy: the reader keeps its own)
  std::string().swap(message);
  std::string problem;
  vtkPolyData* input = updateReader(xml, problem);
  const char* nameAt = names.data();
  if (input && !restoreNames(input, nameAt, names.data() + names.size()))
  {
    input = nullptr;
    problem = "its array names did not come back";
  }
  if (!input)
  {
    std::cerr << "ebremesh: cannot read " << path << ": what VTK's reader made of it is not a valid surface ("
              << problem << ")\n";
    return nullptr;
  }
  // (the surface goes to a producer of its own, and the XML reader with its copies of the document)
  vtkNew<vtkPolyData> surface;
  surface->ShallowCopy(input);
  auto producer = vtkSmartPointer<vtkTrivialProducer>::New();
  producer->SetOutput(surface);
  reader = producer;
  xml = nullptr;
#ifdef __GLIBC__
  malloc_trim(0); // (the document's copies went on the heap: give their pages back)
#endif
  return surface;
}
} // namespace

namespace
{
// `name` as XML attribute text: & < > " ' as entities, each byte of an invalid UTF-8 sequence as '?'
// (`notUtf8` then true; so are control characters, which XML does not allow either).
std::string xmlAttributeText(const std::string& name, bool& notUtf8)
{
  std::string out;
  const auto* b = reinterpret_cast<const unsigned char*>(name.data());
  const size_t n = name.size();
  for (size_t i = 0; i < n;)
  {
    const unsigned char c = b[i];
    size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool valid = len > 0 && i + len <= n && !(c == 0xC0 || c == 0xC1 || c > 0xF4);
    for (size_t k = 1; valid && k < len; ++k)
      valid = (b[i + k] & 0xC0) == 0x80;
    if (valid && len == 3 && ((c == 0xE0 && b[i + 1] < 0xA0) || (c == 0xED && b[i + 1] >= 0xA0)))
      valid = false; // (overlong, or a UTF-16 surrogate)
    if (valid && len == 4 && ((c == 0xF0 && b[i + 1] < 0x90) || (c == 0xF4 && b[i + 1] >= 0x90)))
      valid = false;
    if (valid && len == 1 && c < 0x20 && c != '\t' && c != '\n' && c != '\r')
      valid = false; // (control characters are no XML)
    if (!valid)
    {
      out.push_back('?');
      notUtf8 = true;
      ++i;
      continue;
    }
    switch (c)
    {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out.append(name, i, len);
    }
    i += len;
  }
  return out;
}
} // namespace

struct XmlSafeNames::Saved
{
  vtkSmartPointer<vtkAbstractArray> Array;
  int Component; // -1: the array's name
  std::string Name;
};

XmlSafeNames::XmlSafeNames(vtkPolyData* surface)
{
  forEachArray(surface, [&](vtkAbstractArray* a) {
    bool notUtf8 = false;
    if (a->GetName())
    {
      const std::string name = a->GetName(), text = xmlAttributeText(name, notUtf8);
      if (text != name)
      {
        this->Restore.push_back({ a, -1, name });
        a->SetName(text.c_str());
      }
    }
    if (a->HasAComponentName())
      for (int k = 0; k < a->GetNumberOfComponents(); ++k)
        if (const char* c = a->GetComponentName(k))
        {
          const std::string name = c, text = xmlAttributeText(name, notUtf8);
          if (text != name)
          {
            this->Restore.push_back({ a, k, name });
            a->SetComponentName(k, text.c_str());
          }
        }
    this->NotUtf8Names += notUtf8 ? 1 : 0;
  });
}

XmlSafeNames::~XmlSafeNames()
{
  for (const Saved& s : this->Restore)
    if (s.Component < 0)
      s.Array->SetName(s.Name.c_str());
    else
      s.Array->SetComponentName(s.Component, s.Name.c_str());
}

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
  // (VTK's readers trust what a file says of itself: a PLY header, a legacy file or an OBJ that lies
  // about its counts or indices crashes them, so their files are checked first)
  using Check = std::string (*)(const std::string&);
  const Check check = format == "vtk" ? &checkLegacyVtkFile
    : format == "ply"                 ? &checkPlyFile
    : format == "stl"                 ? &checkStlFile
    : format == "obj"                 ? &checkObjFile
                                      : nullptr;
  if (check && !environmentSwitch("EBREMESH_UNCHECKED_READ"))
  {
    const std::string problem = check(path);
    if (!problem.empty())
    {
      std::cerr << "ebremesh: cannot read " << path << ": " << problem << "\n";
      return nullptr;
    }
  }
  std::string why;
  if (format == "vtp")
    reader = fileReader<vtkXMLPolyDataReader>(path);
  else if (format == "vtk")
    reader = fileReader<vtkPolyDataReader>(path);
  else if (format == "ply")
    reader = fileReader<vtkPLYReader>(path);
  else if (!(reader = geometryIO(format, path, nullptr, why)))
  {
    std::cerr << "ebremesh: cannot read " << path << ": " << why << "\n";
    return nullptr;
  }
  if (environmentSwitch("EBREMESH_READ_IN_PROCESS"))
    return readHere(path, reader);
  return readInChildProcess(path, reader);
}
} // namespace ebremesh
