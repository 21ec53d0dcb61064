// SPDX-License-Identifier: BSD-3-Clause
//
// checkLegacyVtkFile (ebremeshFileCheck.h): a legacy .vtk polydata file walked token by token the way
// VTK 9.2's vtkPolyDataReader and vtkDataReader read it, so that a file which would make the reader
// read past a buffer, allocate what the file cannot hold, or loop for ever is refused first.
//
// The reader's rules, mirrored here:
// - the first line must start "# vtk DataFile Version"; sscanf("%d.%d") on the rest gives the major
//   version, 0 when it does not parse; a major version below 5 means the old cell layout (a count
//   then ids, per cell, in one integer list), 5 and above OFFSETS and CONNECTIVITY arrays;
// - words are read with `>>` into a 256-byte buffer (a longer word is split), lowercased, and matched
//   by prefix ("polygonsX" is a POLYGONS section); numbers are read with `>>` as text in both modes;
// - binary data starts after the rest of the line that announced it (getline into 256 bytes) and is
//   big-endian;
// - after every data array the reader skips blank lines and reads a METADATA block if one starts
//   the next line, up to an empty line.
// Where the file leaves that grammar in a way the reader might follow differently (a word that is
// only partly a number, an unknown METADATA key, a data type this walk does not size) the file is
// refused: the walk only accepts what it can follow byte for byte. The point data and cell data
// after the cells are the reader's: it reads no cells there.
#include "ebremeshFileCheck.h"

#include <cctype>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace ebremesh
{
namespace
{
// The reader's word buffer: `>>` into char[256] keeps 255 characters and leaves the rest.
constexpr size_t WordLimit = 255;
// getline into char[256]: a line of more characters fails the stream.
constexpr size_t LineLimit = 255;
// A run of spaces and carriage returns this long (without a newline) after an array makes VTK 9.2's
// blank-line skipping peek at the same 256 bytes for ever.
constexpr size_t PeekLimit = 256;

bool isSpace(char c)
{
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}

std::string lower(std::string s)
{
  for (char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool startsWith(const std::string& s, const char* prefix)
{
  return s.compare(0, std::strlen(prefix), prefix) == 0;
}

// An optional sign and digits: what `>>` into an integer reads in full.
bool isInteger(const std::string& w)
{
  size_t i = (!w.empty() && (w[0] == '+' || w[0] == '-')) ? 1 : 0;
  if (i >= w.size())
    return false;
  for (; i < w.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(w[i])))
      return false;
  return true;
}

// Sign, digits with at most one point, an optional exponent: what `>>` into a float reads in full
// (no nan, inf or hexadecimal: VTK 9.2's reader stops at those).
bool isDecimal(const std::string& w)
{
  size_t i = (!w.empty() && (w[0] == '+' || w[0] == '-')) ? 1 : 0;
  size_t digits = 0;
  for (; i < w.size() && std::isdigit(static_cast<unsigned char>(w[i])); ++i)
    ++digits;
  if (i < w.size() && w[i] == '.')
    for (++i; i < w.size() && std::isdigit(static_cast<unsigned char>(w[i])); ++i)
      ++digits;
  if (digits == 0)
    return false;
  if (i < w.size() && (w[i] == 'e' || w[i] == 'E'))
  {
    ++i;
    if (i < w.size() && (w[i] == '+' || w[i] == '-'))
      ++i;
    size_t exponent = 0;
    for (; i < w.size() && std::isdigit(static_cast<unsigned char>(w[i])); ++i)
      ++exponent;
    if (exponent == 0)
      return false;
  }
  return i == w.size();
}

// How a data array of a given type name is laid out, in the order vtkDataReader::ReadArray tests
// the (lowercased) name.
enum class Layout
{
  Bits,    // "bit": packed, most significant bit first
  Integer, // ASCII integers; binary Bytes each
  Decimal, // ASCII decimals; binary Bytes each
  String,  // "string", "utf8_string"
  Unknown  // "variant" and anything the reader refuses
};

struct ArrayType
{
  Layout Kind = Layout::Unknown;
  long long Bytes = 0;
};

ArrayType arrayType(const std::string& name)
{
  const std::string t = lower(name);
  auto is = [&t](const char* prefix) { return startsWith(t, prefix); };
  if (is("bit"))
    return { Layout::Bits, 0 };
  if (t == "char" || t == "signed_char")
    return { Layout::Integer, 1 };
  if (is("unsigned_char"))
    return { Layout::Integer, 1 };
  if (is("short"))
    return { Layout::Integer, 2 };
  if (is("unsigned_short"))
    return { Layout::Integer, 2 };
  if (is("vtkidtype"))
    return { Layout::Integer, 4 };
  if (is("int"))
    return { Layout::Integer, 4 };
  if (is("unsigned_int"))
    return { Layout::Integer, 4 };
  if (is("long"))
    return { Layout::Integer, static_cast<long long>(sizeof(long)) };
  if (is("unsigned_long"))
    return { Layout::Integer, static_cast<long long>(sizeof(long)) };
  if (is("vtktypeint64") || is("vtktypeuint64"))
    return { Layout::Integer, 8 };
  if (is("float"))
    return { Layout::Decimal, 4 };
  if (is("double"))
    return { Layout::Decimal, 8 };
  if (is("string") || is("utf8_string"))
    return { Layout::String, 0 };
  return {};
}

class LegacyWalk
{
public:
  LegacyWalk(const std::string& data)
    : Data(data)
  {
  }

  std::string run();

private:
  const std::string& Data;
  size_t Pos = 0;
  bool Binary = false;
  int Major = 0;

  size_t left() const { return Data.size() - Pos; }

  // `>>` into char[256]: skip white space, take at most 255 characters.
  bool word(std::string& w)
  {
    while (Pos < Data.size() && isSpace(Data[Pos]))
      ++Pos;
    if (Pos >= Data.size())
      return false;
    const size_t start = Pos;
    while (Pos < Data.size() && !isSpace(Data[Pos]) && Pos - start < WordLimit)
      ++Pos;
    w.assign(Data, start, Pos - start);
    return true;
  }

  // A word as the reader compares it: a C string, up to its first NUL byte.
  bool name(std::string& w)
  {
    if (!word(w))
      return false;
    w.resize(std::min(w.size(), w.find('\0')));
    return true;
  }

  // vtkDataReader::ReadLine: up to the newline (at most 255 characters kept, the rest of a longer
  // line skipped), as a C string (up to its first NUL byte: a line that starts with one is empty),
  // one trailing carriage return dropped; false at the end of the file.
  bool line(std::string& l)
  {
    if (Pos >= Data.size())
      return false;
    size_t end = Data.find('\n', Pos);
    if (end == std::string::npos)
      end = Data.size();
    l.assign(Data, Pos, std::min(end - Pos, LineLimit));
    l.resize(std::min(l.size(), l.find('\0')));
    if (!l.empty() && l.back() == '\r')
      l.pop_back();
    Pos = end < Data.size() ? end + 1 : end;
    return true;
  }

  // A count announced in the text: a whole word that is an integer in [0, LLONG_MAX].
  bool count(long long& n)
  {
    std::string w;
    if (!word(w) || !isInteger(w) || w[0] == '-' || w.size() > 18)
      return false;
    n = std::stoll(w);
    return true;
  }

  // Binary data begins after the rest of the announcing line, which the reader reads with
  // getline into 256 bytes: it must end within them.
  bool skipToBinaryData()
  {
    const size_t end = Data.find('\n', Pos);
    if (end == std::string::npos || end - Pos >= LineLimit)
      return false;
    Pos = end + 1;
    return true;
  }

  std::string array(const std::string& what, const std::string& typeName, long long tuples, long long components);
  std::string afterArray(const std::string& what, long long components);
  std::string information(const std::string& what, long long keys);
  std::string field();
  std::string legacyCells(const std::string& what);
  std::string cells(const std::string& what);
};

// vtkDataReader::ReadArray for `tuples` x `components` values of `typeName`, then what follows an
// array.
std::string LegacyWalk::array(const std::string& what, const std::string& typeName, long long tuples, long long components)
{
  if (tuples < 0 || components < 1 || components > (1 << 20))
    return what + " announces " + std::to_string(tuples) + " tuples of " + std::to_string(components) +
      " components";
  const ArrayType type = arrayType(typeName);
  if (type.Kind == Layout::Unknown)
    return what + " has the data type '" + typeName + "', which this check does not read";
  if (tuples > static_cast<long long>(Data.size()))
    return what + " announces " + std::to_string(tuples) + " tuples, more than the file holds";
  const long long values = tuples * components; // (both below 2^31 x 2^20)
  const std::string shortFile = what + " announces more values than the file holds";
  if (type.Kind == Layout::String)
  {
    if (Binary)
    {
      if (!skipToBinaryData())
        return what + ": the line before the data does not end";
      for (long long k = 0; k < values; ++k)
      {
        if (left() < 1)
          return shortFile;
        const auto* b = reinterpret_cast<const unsigned char*>(Data.data() + Pos);
        const int tag = b[0] >> 6;
        const size_t head = tag == 3 ? 1 : tag == 2 ? 2 : tag == 1 ? 4 : 8;
        if (left() < head)
          return shortFile;
        unsigned long long length = b[0] & 0x3f;
        for (size_t i = 1; i < head; ++i)
          length = length << 8 | b[i];
        Pos += head;
        if (length > left())
          return shortFile;
        Pos += static_cast<size_t>(length);
      }
    }
    else
    {
      // the rest of the announcing line, then one whole line per value
      for (long long k = 0; k <= values; ++k)
      {
        const size_t end = Data.find('\n', Pos);
        if (end == std::string::npos)
          return shortFile;
        Pos = end + 1;
      }
    }
    return afterArray(what, components);
  }
  if (values == 0)
    return afterArray(what, components); // (the reader reads nothing, not even the line's end)
  if (Binary)
  {
    if (!skipToBinaryData())
      return what + ": the line before the data does not end";
    const long long bytes = type.Kind == Layout::Bits ? (values + 7) / 8 : values * type.Bytes;
    if (bytes > static_cast<long long>(left()))
      return shortFile;
    Pos += static_cast<size_t>(bytes);
    return afterArray(what, components);
  }
  if (values > static_cast<long long>(left()))
    return shortFile;
  std::string w;
  for (long long k = 0; k < values; ++k)
  {
    if (!word(w))
      return shortFile;
    if (!(type.Kind == Layout::Decimal ? isDecimal(w) : isInteger(w)))
      return what + " holds '" + w.substr(0, 40) + "', which is not a number of its type";
  }
  return afterArray(what, components);
}

// After an array the reader skips lines of spaces, then reads a METADATA block if the next line
// starts with it: lines up to an empty one, of which it interprets COMPONENT_NAMES (then one line
// per component) and INFORMATION N (then N keys).
std::string LegacyWalk::afterArray(const std::string& what, long long components)
{
  while (true)
  {
    size_t i = Pos;
    while (i < Data.size() && (Data[i] == ' ' || Data[i] == '\r') && i - Pos < PeekLimit)
      ++i;
    if (i - Pos >= PeekLimit)
      return "after " + what + ", a run of " + std::to_string(PeekLimit) +
        " spaces without a line end (VTK's reader would not stop)";
    if (i < Data.size() && Data[i] == '\n')
    {
      Pos = i + 1;
      continue;
    }
    break;
  }
  if (left() < 8 || lower(Data.substr(Pos, 8)) != "metadata")
    return std::string();
  std::string l;
  line(l);
  while (line(l))
  {
    const std::string key = lower(l);
    if (key.empty())
      return std::string();
    if (startsWith(key, "component_names"))
    {
      for (long long k = 0; k < components && line(l); ++k)
        ;
    }
    else if (startsWith(key, "information"))
    {
      long long keys = 0;
      if (std::sscanf(key.c_str(), "information %lld", &keys) != 1 || keys < 0)
        return what + ": a METADATA INFORMATION line without a key count";
      const std::string problem = information(what, keys);
      if (!problem.empty())
        return problem;
    }
  }
  return std::string();
}

// The keys of an INFORMATION block: "NAME key LOCATION class" then "DATA ..." each. The reader's
// reading of a key depends on its registered type; only the keys VTK's writer puts on data arrays
// (double vectors, "DATA n v1 .. vn" on one line) are followed. A block whose count runs past its
// keys makes VTK 9.2's reader loop.
std::string LegacyWalk::information(const std::string& what, long long keys)
{
  const std::string refused = what + ": a METADATA INFORMATION block this check cannot follow";
  std::string l;
  for (long long k = 0; k < keys; ++k)
  {
    do
      if (!line(l))
        return refused + " (it announces more keys than it holds)";
    while (l.empty());
    char name[256] = {}, location[256] = {};
    if (std::sscanf(l.c_str(), "NAME %255s LOCATION %255s", name, location) != 2)
      return refused;
    const std::string key(name);
    if (key != "L2_NORM_RANGE" && key != "L2_NORM_FINITE_RANGE")
      return refused + " (the key " + key.substr(0, 40) + ")";
    if (!line(l) || !startsWith(l, "DATA "))
      return refused;
    // "DATA n v1 .. vn", all on this line
    std::vector<std::string> words;
    for (size_t i = 5; i < l.size();)
    {
      while (i < l.size() && isSpace(l[i]))
        ++i;
      const size_t start = i;
      while (i < l.size() && !isSpace(l[i]))
        ++i;
      if (i > start)
        words.emplace_back(l, start, i - start);
    }
    if (words.empty() || !isInteger(words[0]) || words[0].size() > 6 ||
      std::stoll(words[0]) != static_cast<long long>(words.size()) - 1)
      return refused;
    for (size_t i = 1; i < words.size(); ++i)
      if (!isDecimal(words[i]))
        return refused;
  }
  return std::string();
}

// FIELD name n, then n arrays "name components tuples type" and their data, or NULL_ARRAY.
std::string LegacyWalk::field()
{
  std::string name, arrayName, type;
  long long arrays = 0;
  if (!this->name(name) || !count(arrays) || arrays > INT_MAX)
    return "a FIELD section without a name and an array count";
  for (long long k = 0; k < arrays; ++k)
  {
    if (!this->name(arrayName))
      return "the FIELD section ends before its " + std::to_string(arrays) + " arrays";
    if (arrayName == "NULL_ARRAY")
      continue;
    long long components = 0, tuples = 0;
    if (!count(components) || !count(tuples) || !this->name(type))
      return "the FIELD array '" + arrayName.substr(0, 40) + "' has no valid sizes and type";
    const std::string problem = array("the FIELD array '" + arrayName.substr(0, 40) + "'", type, tuples, components);
    if (!problem.empty())
      return problem;
  }
  return std::string();
}

// A cell section before version 5: `size` integers, each cell its point count then its point
// ids. VTK 9.2's vtkCellArray::ImportLegacyFormat walks them without a bound: a count that runs
// past `size`, or `size` integers the file does not hold, makes it read past its buffer.
std::string LegacyWalk::legacyCells(const std::string& what)
{
  long long n = 0, size = 0;
  if (!count(n) || !count(size))
    return what + " has no valid cell and integer counts";
  if (size > static_cast<long long>(left()) / (Binary ? 4 : 1))
    return what + " announces " + std::to_string(size) + " integers, more than the file holds";
  std::vector<long long> v(static_cast<size_t>(size));
  if (Binary)
  {
    if (!skipToBinaryData())
      return what + ": the line before the data does not end";
    if (4 * size > static_cast<long long>(left()))
      return what + " announces " + std::to_string(size) + " integers, more than the file holds";
    for (long long k = 0; k < size; ++k)
    {
      const auto* b = reinterpret_cast<const unsigned char*>(Data.data() + Pos + 4 * k);
      v[static_cast<size_t>(k)] = static_cast<int32_t>(static_cast<uint32_t>(b[0]) << 24 |
        static_cast<uint32_t>(b[1]) << 16 | static_cast<uint32_t>(b[2]) << 8 | b[3]);
    }
    Pos += static_cast<size_t>(4 * size);
  }
  else
  {
    std::string w;
    for (long long k = 0; k < size; ++k)
    {
      if (!word(w))
        return what + " ends before its " + std::to_string(size) + " integers";
      if (!isInteger(w) || w.size() > 11)
        return what + " holds a value that is not an integer";
      const long long value = std::stoll(w);
      if (value < INT_MIN || value > INT_MAX)
        return what + " holds a value that is not an integer";
      v[static_cast<size_t>(k)] = value;
    }
  }
  long long cells = 0;
  for (long long k = 0; k < size; ++cells)
  {
    const long long points = v[static_cast<size_t>(k)];
    if (points < 0 || points > size - k - 1)
      return what + ": cell " + std::to_string(cells) + " counts " + std::to_string(points) +
        " points, past the section's end";
    k += 1 + points;
  }
  if (cells != n)
    return what + " announces " + std::to_string(n) + " cells but holds " + std::to_string(cells);
  return std::string();
}

// A cell section from version 5: the sizes of two arrays, then OFFSETS and CONNECTIVITY (their
// values are the filter's to check).
std::string LegacyWalk::cells(const std::string& what)
{
  if (Major < 5)
    return legacyCells(what);
  long long offsets = 0, connectivity = 0;
  if (!count(offsets) || !count(connectivity))
    return what + " has no valid array sizes";
  if (offsets < 1)
    return std::string(); // (the reader reads no arrays)
  std::string w, type;
  if (!name(w) || lower(w) != "offsets" || !name(type))
    return what + " has no OFFSETS array";
  std::string problem = array(what + " OFFSETS", type, offsets, 1);
  if (!problem.empty())
    return problem;
  if (!name(w) || lower(w) != "connectivity" || !name(type))
    return what + " has no CONNECTIVITY array";
  return array(what + " CONNECTIVITY", type, connectivity, 1);
}

std::string LegacyWalk::run()
{
  std::string l, w;
  // anything but a polydata file of this layout is the reader's to refuse
  if (!line(l) || l.compare(0, 22, "# vtk DataFile Version") != 0)
    return std::string();
  int minor = 0;
  if (std::sscanf(l.c_str() + 22, "%d.%d", &Major, &minor) != 2)
    Major = 0;
  if (!line(l) || !name(w))
    return std::string();
  w = lower(w);
  if (startsWith(w, "binary"))
    Binary = true;
  else if (!startsWith(w, "ascii"))
    return std::string();
  if (!name(w) || !startsWith(lower(w), "dataset") || !name(w) || !startsWith(lower(w), "polydata"))
    return std::string();
  while (name(w))
  {
    w = lower(w);
    std::string problem;
    if (startsWith(w, "field"))
      problem = field();
    else if (startsWith(w, "points"))
    {
      long long n = 0;
      std::string type;
      if (!count(n) || !name(type))
        return "POINTS has no valid count and type";
      problem = array("POINTS", type, n, 3);
    }
    else if (startsWith(w, "vertices"))
      problem = cells("VERTICES");
    else if (startsWith(w, "lines"))
      problem = cells("LINES");
    else if (startsWith(w, "polygons"))
      problem = cells("POLYGONS");
    else if (startsWith(w, "triangle_strips"))
      problem = cells("TRIANGLE_STRIPS");
    else
      return std::string(); // (CELL_DATA, POINT_DATA: no cells follow; anything else: the reader's error)
    if (!problem.empty())
      return problem;
  }
  return std::string();
}
} // namespace

std::string checkLegacyVtkFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return "it cannot be opened";
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad())
    return "it cannot be read";
  return LegacyWalk(data).run();
}
} // namespace ebremesh
