// SPDX-License-Identifier: BSD-3-Clause
//
// The file checks of ebremesh (ebremeshFileCheck.h). PLY: the header parsed, the body walked row by
// row the way vtkPLY reads it, every count checked against what the file holds. STL: the binary
// triangle count against the file's size. OBJ: every index against what the file holds. (Legacy VTK:
// ebremeshLegacyVtkCheck.cxx.)
#include "ebremeshFileCheck.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
#include <vector>

namespace ebremesh
{
namespace
{
enum class Format
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

struct Property
{
  std::string Name;
  int Size = 0;      // bytes of a scalar, or of a list's items
  int CountSize = 0; // a list: bytes of its count; 0 for a scalar
  bool CountSigned = false;
  bool ItemSigned = false, ItemFloat = false;
  bool PointIds = false; // the face element's vertex_indices: each item must name a vertex
  bool IsList() const { return CountSize > 0; }
};

struct Element
{
  std::string Name;
  long long Count = 0;
  std::vector<Property> Properties;
};

// Bytes of a PLY scalar type, 0 for an unknown name; `isSigned` for the integer types with a sign.
int typeSize(const std::string& t, bool& isSigned)
{
  isSigned = t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8")
    return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16")
    return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64")
    return 8;
  return 0;
}

// A header line's words as vtkPLY::get_words makes them: the line is a C string (it ends at a NUL
// byte), "vertex_index" becomes "vertex_indices" with the rest of the line dropped, tabs and
// carriage returns are spaces, and words are separated by spaces only.
std::vector<std::string> words(std::string line)
{
  line.resize(std::min(line.size(), line.find('\0')));
  const size_t index = line.find("vertex_index");
  if (index != std::string::npos)
    line = line.substr(0, index) + "vertex_indices";
  std::vector<std::string> w;
  std::string word;
  for (char c : line + " ")
    if (c == ' ' || c == '\t' || c == '\r')
    {
      if (!word.empty())
        w.push_back(word);
      word.clear();
    }
    else
      word += c;
  return w;
}

bool parseCount(const std::string& s, long long& n)
{
  if (s.empty() || s.size() > 12)
    return false;
  for (char c : s)
    if (c < '0' || c > '9')
      return false;
  n = std::atoll(s.c_str());
  return n >= 0 && n <= 0x7fffffffLL;
}

bool isNumber(const char* s, const char* end)
{
  if (s == end)
    return false;
  const std::string w(s, end);
  errno = 0;
  char* stop = nullptr;
  std::strtod(w.c_str(), &stop);
  return stop == w.c_str() + w.size();
}

// The header: elements and their properties, and where the body starts. Empty on success.
std::string parseHeader(const std::string& data, Format& format, std::vector<Element>& elements, size_t& bodyStart)
{
  size_t pos = 0;
  int lineNo = 0;
  bool sawFormat = false;
  for (;;)
  {
    if (pos >= data.size() || pos > static_cast<size_t>(MaxHeaderBytes))
      return pos >= data.size() ? "its header has no end_header line"
                                : "its header is longer than 1 MiB without an end_header line";
    size_t eol = data.find('\n', pos);
    if (eol == std::string::npos)
      return "its header has no end_header line";
    std::string line = data.substr(pos, eol - pos);
    pos = eol + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (line.size() > static_cast<size_t>(MaxAsciiLine))
      return "header line " + std::to_string(lineNo) + " is longer than the reader's line buffer";
    const std::vector<std::string> w = words(line);
    if (lineNo == 1)
    {
      if (w.size() != 1 || w[0] != "ply")
        return "it does not start with the line 'ply'";
      continue;
    }
    // (a line without words ends the reader's header: what follows would be read as the body)
    if (w.empty())
      return "header line " + std::to_string(lineNo) + " is empty: the reader would end the header there";
    if (w[0] == "comment" || w[0] == "obj_info")
      continue;
    const std::string where = "header line " + std::to_string(lineNo);
    if (w[0] == "format")
    {
      if (w.size() != 3 || w[2] != "1.0")
        return where + ": the format line is not 'format TYPE 1.0'";
      if (w[1] == "ascii")
        format = Format::Ascii;
      else if (w[1] == "binary_little_endian")
        format = Format::BinaryLittleEndian;
      else if (w[1] == "binary_big_endian")
        format = Format::BinaryBigEndian;
      else
        return where + ": unknown format '" + w[1] + "'";
      sawFormat = true;
    }
    else if (w[0] == "element")
    {
      Element e;
      if (w.size() != 3 || !parseCount(w[2], e.Count))
        return where + ": an element line is not 'element NAME COUNT' with a count below 2^31";
      e.Name = w[1];
      for (const Element& other : elements)
        if (other.Name == e.Name)
          return where + ": a second element named '" + e.Name + "'";
      elements.push_back(e);
    }
    else if (w[0] == "property")
    {
      if (elements.empty())
        return where + ": a property before any element";
      Property p;
      bool isSigned = false;
      if (w.size() == 5 && w[1] == "list")
      {
        p.CountSize = typeSize(w[2], p.CountSigned);
        p.Size = typeSize(w[3], p.ItemSigned);
        p.ItemFloat = w[3] == "float" || w[3] == "float32" || w[3] == "double" || w[3] == "float64";
        p.Name = w[4];
        p.PointIds = elements.back().Name == "face" && (p.Name == "vertex_indices" || p.Name == "vertex_index");
        if (p.PointIds && p.ItemFloat)
          return where + ": the faces' vertex indices are not of an integer type";
        if (p.CountSize == 0 || p.Size == 0)
          return where + ": a list property of unknown type";
        if (w[2] == "float" || w[2] == "float32" || w[2] == "double" || w[2] == "float64")
          return where + ": a list whose count is not an integer type";
      }
      else if (w.size() == 3)
      {
        p.Size = typeSize(w[1], isSigned);
        p.Name = w[2];
        if (p.Size == 0)
          return where + ": a property of unknown type '" + w[1] + "'";
      }
      else
        return where + ": a property line is not 'property TYPE NAME' or 'property list TYPE TYPE NAME'";
      elements.back().Properties.push_back(p);
    }
    else if (w[0] == "end_header")
    {
      bodyStart = pos;
      break;
    }
    else
      return where + ": unknown keyword '" + w[0] + "'";
  }
  if (!sawFormat)
    return "its header has no format line";
  // VTK's reader reads the rows of the vertex and face elements only, from where it is in the file:
  // the rows of another element before them are not skipped but read as theirs
  size_t lastRead = 0;
  for (size_t k = 0; k < elements.size(); ++k)
    if (elements[k].Name == "vertex" || elements[k].Name == "face")
      lastRead = k;
  for (size_t k = 0; k < lastRead; ++k)
    if (elements[k].Name != "vertex" && elements[k].Name != "face" && elements[k].Count > 0)
      return "its element '" + elements[k].Name.substr(0, 40) + "' comes before the vertex or face element, and VTK's reader would read its rows as theirs";
  bool vertex = false;
  for (const Element& e : elements)
    if (e.Name == "vertex")
    {
      // (each of x, y and z: without one the reader frees its file and reads it on)
      bool has[3] = { false, false, false };
      for (const Property& p : e.Properties)
        for (int k = 0; k < 3; ++k)
          has[k] = has[k] || (!p.IsList() && p.Name == std::string(1, static_cast<char>('x' + k)));
      vertex = has[0] && has[1] && has[2];
    }
  if (!vertex)
    return "it has no vertex element with x, y and z";
  for (const Element& e : elements)
    if (e.Name == "face")
    {
      bool ids = false;
      for (const Property& p : e.Properties)
        ids = ids || p.PointIds;
      // (without it the reader makes cells of uninitialised ids)
      if (!ids)
        return "its face element has no list property vertex_indices";
    }
  return std::string();
}

long long readCount(const unsigned char* p, int size, bool isSigned, bool bigEndian)
{
  uint64_t v = 0;
  for (int k = 0; k < size; ++k)
    v |= static_cast<uint64_t>(p[bigEndian ? k : size - 1 - k]) << (8 * (size - 1 - k));
  if (isSigned && size < 8 && (v >> (8 * size - 1)) & 1)
    return static_cast<long long>(v) - (1LL << (8 * size));
  return static_cast<long long>(v);
}

std::string rowProblem(const Element& e, long long row, const std::string& what)
{
  return "element '" + e.Name + "' row " + std::to_string(row + 1) + " of " + std::to_string(e.Count) +
    ": " + what;
}

long long vertexCount(const std::vector<Element>& elements)
{
  for (const Element& e : elements)
    if (e.Name == "vertex")
      return e.Count;
  return 0;
}

std::string checkBinaryBody(const std::string& data, size_t pos, const std::vector<Element>& elements, bool bigEndian)
{
  const long long vertices = vertexCount(elements);
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const size_t n = data.size();
  for (const Element& e : elements)
  {
    bool fixed = true;
    size_t rowBytes = 0;
    for (const Property& p : e.Properties)
    {
      fixed = fixed && !p.IsList();
      rowBytes += static_cast<size_t>(p.Size);
    }
    if (fixed)
    {
      // (rows of scalars only: one size check for the whole element)
      const unsigned long long need = static_cast<unsigned long long>(rowBytes) * static_cast<unsigned long long>(e.Count);
      if (need > n - pos)
        return "the header announces " + std::to_string(e.Count) + " '" + e.Name + "' rows of " +
          std::to_string(rowBytes) + " bytes, but the file holds only " + std::to_string((n - pos) / (rowBytes ? rowBytes : 1)) +
          " of them";
      pos += static_cast<size_t>(need);
      continue;
    }
    for (long long r = 0; r < e.Count; ++r)
      for (const Property& p : e.Properties)
      {
        if (!p.IsList())
        {
          if (static_cast<size_t>(p.Size) > n - pos)
            return rowProblem(e, r, "the file ends (the header announces more rows than it holds)");
          pos += static_cast<size_t>(p.Size);
          continue;
        }
        if (static_cast<size_t>(p.CountSize) > n - pos)
          return rowProblem(e, r, "the file ends (the header announces more rows than it holds)");
        const long long count = readCount(bytes + pos, p.CountSize, p.CountSigned, bigEndian);
        pos += static_cast<size_t>(p.CountSize);
        if (count < 0 || count > MaxListLength)
          return rowProblem(e, r, "a list of " + std::to_string(count) + " items");
        if (p.PointIds && count > MaxFacePoints)
          return rowProblem(e, r, "a face of " + std::to_string(count) + " points (VTK's reader keeps " +
            std::to_string(MaxFacePoints) + " at most)");
        const unsigned long long need = static_cast<unsigned long long>(count) * static_cast<unsigned long long>(p.Size);
        if (need > n - pos)
          return rowProblem(e, r, "the file ends inside a list");
        if (p.PointIds)
          for (long long j = 0; j < count; ++j)
          {
            const long long id = readCount(bytes + pos + j * p.Size, p.Size, p.ItemSigned, bigEndian);
            if (id < 0 || id >= vertices)
              return rowProblem(e, r, "point id " + std::to_string(id) + " does not exist (" + std::to_string(vertices) + " vertices)");
          }
        pos += static_cast<size_t>(need);
      }
  }
  return std::string();
}

std::string checkAsciiBody(const std::string& data, size_t pos, const std::vector<Element>& elements)
{
  const long long vertices = vertexCount(elements);
  const size_t n = data.size();
  std::vector<std::pair<const char*, const char*>> w;
  for (const Element& e : elements)
    for (long long r = 0; r < e.Count; ++r)
    {
      if (pos >= n)
        return rowProblem(e, r, "the file ends (the header announces more rows than it holds)");
      size_t eol = data.find('\n', pos);
      // (the reader needs the line's end: getline fails on a last line without one)
      if (eol == std::string::npos)
        return rowProblem(e, r, "the file ends without a line end");
      if (eol - pos > static_cast<size_t>(MaxAsciiLine))
        return rowProblem(e, r, "the line is longer than the reader's line buffer");
      // (the reader's lines are C strings, and it rewrites "vertex_index" in every line it reads)
      const std::string_view row(data.data() + pos, eol - pos);
      if (row.find('\0') != std::string_view::npos || row.find("vertex_index") != std::string_view::npos)
        return rowProblem(e, r, "the line holds a NUL byte or the word vertex_index");
      w.clear();
      for (size_t i = pos; i < eol;)
      {
        while (i < eol && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r'))
          ++i;
        const size_t start = i;
        while (i < eol && data[i] != ' ' && data[i] != '\t' && data[i] != '\r')
          ++i;
        if (i > start)
          w.emplace_back(data.data() + start, data.data() + i);
      }
      pos = eol + 1;
      size_t k = 0;
      for (const Property& p : e.Properties)
      {
        if (k >= w.size())
          return rowProblem(e, r, "the line has fewer values than the element's properties");
        if (!isNumber(w[k].first, w[k].second))
          return rowProblem(e, r, "'" + std::string(w[k].first, w[k].second) + "' is not a number");
        if (!p.IsList())
        {
          ++k;
          continue;
        }
        long long count = 0;
        if (!parseCount(std::string(w[k].first, w[k].second), count) || count > MaxListLength)
          return rowProblem(e, r, "a list count that is not an integer in [0, 2^20]");
        if (p.PointIds && count > MaxFacePoints)
          return rowProblem(e, r, "a face of " + std::to_string(count) + " points (VTK's reader keeps " +
            std::to_string(MaxFacePoints) + " at most)");
        ++k;
        if (w.size() - k < static_cast<size_t>(count))
          return rowProblem(e, r, "the line has fewer list items than its count");
        for (long long j = 0; j < count; ++j, ++k)
        {
          const std::string item(w[k].first, w[k].second);
          if (!isNumber(w[k].first, w[k].second))
            return rowProblem(e, r, "'" + item + "' is not a number");
          long long id = 0;
          if (p.PointIds && (!parseCount(item, id) || id >= vertices))
            return rowProblem(e, r, "point id " + item + " does not exist (" + std::to_string(vertices) + " vertices)");
        }
      }
    }
  return std::string();
}
} // namespace

std::string checkPlyFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return "it cannot be opened";
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad())
    return "it cannot be read";
  Format format = Format::Ascii;
  std::vector<Element> elements;
  size_t body = 0;
  std::string problem = parseHeader(data, format, elements, body);
  if (!problem.empty())
    return problem;
  return format == Format::Ascii ? checkAsciiBody(data, body, elements)
                                 : checkBinaryBody(data, body, elements, format == Format::BinaryBigEndian);
}

std::string checkStlFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
    return "it cannot be opened";
  const long long size = static_cast<long long>(in.tellg());
  in.seekg(0);
  char head[84] = {};
  in.read(head, 84);
  const long long got = in.gcount();
  // VTK's reader tells binary from ASCII by the bytes, not by the word "solid", which many binary
  // exporters write into their header: a file whose first 256 bytes are all text is ASCII
  bool text = got >= 5 && std::strncmp(head, "solid", 5) == 0;
  if (text)
  {
    char more[256] = {};
    in.clear();
    in.seekg(0);
    in.read(more, 256);
    for (std::streamsize k = 0; k < in.gcount() && text; ++k)
    {
      const unsigned char ch = static_cast<unsigned char>(more[k]);
      text = ch == '\t' || ch == '\n' || ch == '\r' || (ch >= 32 && ch < 127);
    }
  }
  if (text)
    return std::string(); // (ASCII: the reader stops where the text stops)
  if (got < 84)
    return "it is shorter than a binary STL header (84 bytes) and is not an ASCII STL";
  const auto* b = reinterpret_cast<const unsigned char*>(head + 80);
  const long long count = static_cast<long long>(b[0]) | static_cast<long long>(b[1]) << 8 |
    static_cast<long long>(b[2]) << 16 | static_cast<long long>(b[3]) << 24;
  if (84 + 50 * count > size)
    return "its header counts " + std::to_string(count) + " triangles, but the file holds only " +
      std::to_string((size - 84) / 50);
  return std::string();
}

namespace
{
// vtkOBJReader (VTK 9.2) reads lines with fgets into this many bytes; a longer line is its error.
constexpr size_t ObjMaxLine = 1024 * 256 - 1;
// usemtl's name goes with sscanf("%s") into a buffer of this many bytes.
constexpr size_t ObjMaxMaterialName = 99;

struct ObjLine
{
  std::string Command, Rest; // the first word; what follows it (after one separating character)
};

ObjLine splitObjLine(const std::string& line)
{
  size_t i = 0;
  while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])))
    ++i;
  const size_t start = i;
  while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])))
    ++i;
  ObjLine l;
  l.Command = line.substr(start, i - start);
  l.Rest = i < line.size() ? line.substr(i + 1) : std::string();
  return l;
}

bool materialNameFits(const std::string& rest)
{
  size_t i = 0;
  while (i < rest.size() && std::isspace(static_cast<unsigned char>(rest[i])))
    ++i;
  size_t n = 0;
  while (i + n < rest.size() && !std::isspace(static_cast<unsigned char>(rest[i + n])))
    ++n;
  return n <= ObjMaxMaterialName;
}
} // namespace

std::string checkObjFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return "it cannot be opened";
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.find('\0') != std::string::npos)
    return "it holds a NUL byte: it is not a text file";
  std::vector<std::string> lines;
  for (size_t pos = 0; pos < data.size();)
  {
    size_t end = data.find('\n', pos);
    end = end == std::string::npos ? data.size() : end + 1;
    if (end - pos > ObjMaxLine)
      return "line " + std::to_string(lines.size() + 1) + " is longer than the reader's " +
        std::to_string(ObjMaxLine + 1) + " bytes";
    lines.push_back(data.substr(pos, end - pos));
    pos = end;
  }
  // the reader's first pass: the texture coordinates it will index, and the material names
  long long texCoords = 0;
  for (size_t k = 0; k < lines.size(); ++k)
  {
    const ObjLine l = splitObjLine(lines[k]);
    if (l.Command == "vt")
      ++texCoords;
    else if (l.Command == "usemtl" && !materialNameFits(l.Rest))
      return "line " + std::to_string(k + 1) + ": a material name longer than the reader's " +
        std::to_string(ObjMaxMaterialName) + " characters";
  }
  // the second pass: every index of a face, line or point element, 1-based or (negative) relative
  // to what came before, must name a vertex, texture coordinate or normal the file holds. The
  // reader indexes texture coordinates as it reads the face, the rest when it builds its output.
  long long vertices = 0, normals = 0, seenTexCoords = 0;
  long long maxVertex = -1, minVertex = 0, maxNormal = -1, minNormal = 0;
  for (size_t k = 0; k < lines.size(); ++k)
  {
    const ObjLine l = splitObjLine(lines[k]);
    const std::string at = "line " + std::to_string(k + 1);
    if (l.Command == "v")
      ++vertices;
    else if (l.Command == "vn")
      ++normals;
    else if (l.Command == "vt")
      ++seenTexCoords;
    else if (l.Command == "f" || l.Command == "l" || l.Command == "p")
    {
      std::string rest = l.Rest;
      size_t i = 0;
      while (true)
      {
        while (i < rest.size() && std::isspace(static_cast<unsigned char>(rest[i])))
          ++i;
        if (i >= rest.size())
          break;
        const char* p = rest.c_str() + i;
        int v = 0, t = 0, n = 0;
        bool hasT = false, hasN = false;
        if (l.Command == "f" && std::sscanf(p, "%d/%d/%d", &v, &t, &n) == 3)
          hasT = hasN = true;
        else if (l.Command == "f" && std::sscanf(p, "%d//%d", &v, &n) == 2)
          hasN = true;
        else if (l.Command == "f" && std::sscanf(p, "%d/%d", &v, &t) == 2)
          hasT = true;
        else if (l.Command == "l" && std::sscanf(p, "%d/%d", &v, &t) == 2)
          ;
        else if (std::sscanf(p, "%d", &v) == 1)
          ;
        else if (std::strcmp(p, "\\\n") == 0)
        {
          // a backslash continuation: the next line is more of this element
          if (++k >= lines.size())
            return std::string(); // (the reader's error)
          rest = lines[k];
          i = 0;
          continue;
        }
        else
          return std::string(); // (the reader's error: it builds nothing)
        const long long vAbs = v < 0 ? vertices + v : static_cast<long long>(v) - 1;
        maxVertex = std::max(maxVertex, vAbs);
        minVertex = std::min(minVertex, vAbs);
        if (hasT)
        {
          const long long tAbs = t < 0 ? seenTexCoords + t : static_cast<long long>(t) - 1;
          if (tAbs < 0 || tAbs >= texCoords)
            return at + ": texture coordinate " + std::to_string(t) + " does not exist (" +
              std::to_string(texCoords) + " in the file)";
        }
        if (hasN)
        {
          const long long nAbs = n < 0 ? normals + n : static_cast<long long>(n) - 1;
          maxNormal = std::max(maxNormal, nAbs);
          minNormal = std::min(minNormal, nAbs);
        }
        while (i < rest.size() && !std::isspace(static_cast<unsigned char>(rest[i])))
          ++i;
      }
    }
    else if (l.Command == "usemtl" && !materialNameFits(l.Rest))
      return at + ": a material name longer than the reader's " + std::to_string(ObjMaxMaterialName) + " characters";
  }
  if (minVertex < 0 || maxVertex >= vertices)
    return "an element names vertex " + std::to_string((minVertex < 0 ? minVertex : maxVertex) + 1) +
      " (counted from 1), but the file holds " + std::to_string(vertices);
  if (minNormal < 0 || maxNormal >= normals)
    return "an element names normal " + std::to_string((minNormal < 0 ? minNormal : maxNormal) + 1) +
      " (counted from 1), but the file holds " + std::to_string(normals);
  return std::string();
}

} // namespace ebremesh
