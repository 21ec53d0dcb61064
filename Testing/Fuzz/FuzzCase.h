// SPDX-License-Identifier: BSD-3-Clause
// Decodes a fuzzer's bytes into one remesh case: a small triangle soup (at most MaxPoints points and
// MaxTriangles triangles, broken ones included) and the options. Every byte string decodes to some
// case; missing bytes read as 0. The format (also written by make_corpus.py):
//
//   byte 0   flags: 1 initialSimplification, 2 allowFlips, 4 finalRelocation, 8 absolute delta
//            (else relative to the bounding-box diagonal, as the filter does), 16 drop faces that
//            repeat a vertex first (as the filter does), 32 raw soup (else a shape plus mutations),
//            64 run twice and compare (determinism; the second run on the input scaled by a power of
//            two, which must give the first output scaled exactly), 128 abort through the progress
//            callback
//   byte 1   theta: 0..240 -> 60 * b / 240 degrees, 241..255 special values (60, NaN, < 0, ...)
//   byte 2   delta: 0..239 -> 10^(-9 + 10 b / 239) (relative or absolute), 240..255 special values
//   byte 3   simplificationAngleGuard = 60 * b / 255
//   byte 4   caps: low nibble k < 2 default vertex cap, else (referenced vertices) - 3 + 4 (k - 2);
//            high nibble k < 2 default operation cap, else 8 (k - 1)^2. The defaults allow 1000 vertices
//            more than the input, runs that take seconds under the sanitizers, so they come one time
//            in eight.
//   byte 5   certifyDepth = b % 50 - 5 (the core clamps it to [0, 40]); coarsening on where b / 50
//            is even; 2 threads where b / 100 is odd, else 1 (with flag 64 the second run takes
//            the other number: the output must not depend on it)
//   byte 6   b % 32: progress calls before the callback asks to abort (with flag 128); b / 32 - 4: the
//            power of two of the second run (with flag 64)
//   raw:     byte n, n % 41 points of 3 bytes ((b - 128) / 8, a lattice: many exact coplanar and
//            collinear configurations), byte m, m % 61 triangles of 3 index bytes (b < 250: b % n,
//            else -1, n, n + 1, INT_MAX, INT_MIN, -7)
//   shape:   byte shape, 2 parameter bytes, byte scale (a power of two: 0..223 -> 2^((b + 20) % 41 - 20);
//            224..237 -> 2^-180..2^-141 and 238..251 -> 2^140..2^179, around the limits of the sizes
//            remesh() accepts (1e-50 and 1e50 are about 2^-166 and 2^166); 252..255 -> 2^+-600, 2^+-900),
//            byte offset (192..255: a translation by 2^(b - 192) times the size), then mutations
//            (opcode byte + arguments) until the bytes end (at most 24)
#ifndef FuzzCase_h
#define FuzzCase_h

#include "ebrMesh.h"
#include "ebrRemesher.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace fuzz
{
using ebr::Vec3;
using Tris = std::vector<std::array<int, 3>>;
constexpr int MaxPoints = 40;
constexpr int MaxTriangles = 60;

class Bytes
{
public:
  Bytes(const uint8_t* d, size_t n)
    : D(d)
    , N(n)
  {
  }
  uint8_t next() { return I < N ? D[I++] : 0; }
  bool done() const { return I >= N; }
  double unit() { return next() / 255.0; }         // [0, 1]
  double signedUnit() { return (next() - 128) / 128.0; } // [-1, 1)

private:
  const uint8_t* D;
  size_t N, I = 0;
};

struct Case
{
  std::vector<Vec3> P;
  Tris T;
  ebr::Options Opt;
  double DeltaValue = 0; // decoded delta: a fraction of the diagonal, or a distance
  bool Absolute = false;
  bool DropRepeated = false;
  bool Twice = false;
  int TwiceShift = 0; // the second run remeshes the input scaled by 2^TwiceShift
  int AbortAfter = -1; // progress calls answered true before the first false; -1: no callback
  int Shape = -1;      // -1 raw
  int Mutations = 0;
  int ScaleExponent = 0, OffsetExponent = -1;
  int VertexCapCode = 0; // resolved once the referenced vertices are known
};

// ---- shapes at unit size -------------------------------------------------------------------------
namespace shapes
{
constexpr double Pi = 3.14159265358979323846;

inline void tetrahedron(Case& c)
{
  c.P = { Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1) };
  c.T = { { 0, 1, 2 }, { 0, 3, 1 }, { 0, 2, 3 }, { 1, 3, 2 } };
}

inline void octahedron(Case& c, double flatten)
{
  c.P = { Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, flatten),
    Vec3(0, 0, -flatten) };
  c.T = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 },
    { 0, 3, 5 } };
}

inline void cube(Case& c, bool alternate)
{
  c.P.clear();
  for (int i = 0; i < 8; ++i)
    c.P.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  // quads, counter-clockwise seen from outside
  const int q[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
    { 1, 3, 7, 5 } };
  c.T.clear();
  for (const auto& f : q)
    if (alternate)
    {
      c.T.push_back({ f[0], f[1], f[3] });
      c.T.push_back({ f[1], f[2], f[3] });
    }
    else
    {
      c.T.push_back({ f[0], f[1], f[2] });
      c.T.push_back({ f[0], f[2], f[3] });
    }
}

inline void icosahedron(Case& c)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  c.P = { Vec3(-1, t, 0), Vec3(1, t, 0), Vec3(-1, -t, 0), Vec3(1, -t, 0), Vec3(0, -1, t), Vec3(0, 1, t),
    Vec3(0, -1, -t), Vec3(0, 1, -t), Vec3(t, 0, -1), Vec3(t, 0, 1), Vec3(-t, 0, -1), Vec3(-t, 0, 1) };
  c.T = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 },
    { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 },
    { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
}

// Open (w x h)-cell height field; `bump` bends it, `pattern` picks the diagonals.
inline void grid(Case& c, int w, int h, double bump, int pattern)
{
  c.P.clear();
  c.T.clear();
  for (int j = 0; j <= h; ++j)
    for (int i = 0; i <= w; ++i)
    {
      double x = double(i) / w, y = double(j) / h;
      c.P.emplace_back(x, y, bump * std::sin(Pi * x) * std::sin(Pi * y));
    }
  auto id = [&](int i, int j) { return j * (w + 1) + i; };
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i)
    {
      const int a = id(i, j), b = id(i + 1, j), cc = id(i + 1, j + 1), d = id(i, j + 1);
      const bool diag = pattern == 0 ? false : pattern == 1 ? true : ((i + j) % 2 == 0);
      if (diag)
      {
        c.T.push_back({ a, b, cc });
        c.T.push_back({ a, cc, d });
      }
      else
      {
        c.T.push_back({ a, b, d });
        c.T.push_back({ b, cc, d });
      }
    }
}

// UV sphere: needles at the poles.
inline void uvSphere(Case& c, int nu, int nv)
{
  c.P.clear();
  c.T.clear();
  c.P.emplace_back(0, 0, 1);
  for (int j = 1; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
    {
      double th = 2 * Pi * i / nu, ph = Pi * j / nv;
      c.P.emplace_back(std::sin(ph) * std::cos(th), std::sin(ph) * std::sin(th), std::cos(ph));
    }
  c.P.emplace_back(0, 0, -1);
  const int south = static_cast<int>(c.P.size()) - 1;
  auto id = [&](int i, int j) { return 1 + (j - 1) * nu + (i % nu); };
  for (int i = 0; i < nu; ++i)
  {
    c.T.push_back({ 0, id(i, 1), id(i + 1, 1) });
    c.T.push_back({ south, id(i + 1, nv - 1), id(i, nv - 1) });
  }
  for (int j = 1; j + 1 < nv; ++j)
    for (int i = 0; i < nu; ++i)
    {
      c.T.push_back({ id(i, j), id(i, j + 1), id(i + 1, j + 1) });
      c.T.push_back({ id(i, j), id(i + 1, j + 1), id(i + 1, j) });
    }
}

// Torus (n x m); r > R makes it cross itself.
inline void torus(Case& c, int n, int m, double R, double r)
{
  c.P.clear();
  c.T.clear();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      double u = 2 * Pi * i / n, v = 2 * Pi * j / m;
      c.P.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  auto id = [&](int i, int j) { return (i % n) * m + (j % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      c.T.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      c.T.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
}

// Moebius strip, n segments: non-orientable with one boundary loop.
inline void moebius(Case& c, int n)
{
  c.P.clear();
  c.T.clear();
  for (int i = 0; i < n; ++i)
  {
    double u = 2 * Pi * i / n;
    for (int s = -1; s <= 1; s += 2)
    {
      double w = 0.3 * s;
      c.P.emplace_back((1 + w * std::cos(u / 2)) * std::cos(u), (1 + w * std::cos(u / 2)) * std::sin(u),
        w * std::sin(u / 2));
    }
  }
  for (int i = 0; i < n; ++i)
  {
    int a = 2 * i, b = 2 * i + 1, cc, d;
    if (i + 1 < n)
    {
      cc = 2 * (i + 1);
      d = 2 * (i + 1) + 1;
    }
    else
    {
      cc = 1; // the half twist swaps the sides
      d = 0;
    }
    c.T.push_back({ a, cc, b });
    c.T.push_back({ b, cc, d });
  }
}

// Open cylinder, n around, rows rows of quads.
inline void cylinder(Case& c, int n, int rows, double height)
{
  c.P.clear();
  c.T.clear();
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i < n; ++i)
    {
      double u = 2 * Pi * i / n;
      c.P.emplace_back(std::cos(u), std::sin(u), height * j / rows);
    }
  auto id = [&](int i, int j) { return j * n + (i % n); };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < n; ++i)
    {
      c.T.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      c.T.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
}

// Disk (fan around a centre, k rim points), optionally closed into a double cone.
inline void fan(Case& c, int k, double apex, bool closed)
{
  c.P.clear();
  c.T.clear();
  c.P.emplace_back(0, 0, apex);
  for (int i = 0; i < k; ++i)
    c.P.emplace_back(std::cos(2 * Pi * i / k), std::sin(2 * Pi * i / k), 0);
  for (int i = 0; i < k; ++i)
    c.T.push_back({ 0, 1 + i, 1 + (i + 1) % k });
  if (closed)
  {
    c.P.emplace_back(0, 0, -apex);
    const int s = k + 1;
    for (int i = 0; i < k; ++i)
      c.T.push_back({ s, 1 + (i + 1) % k, 1 + i });
  }
}

// Figure-8 immersion of the Klein bottle on an (n x m) grid: (u + 2 pi, v) ~ (u, -v).
inline void klein(Case& c, int n, int m)
{
  c.P.clear();
  c.T.clear();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      double u = 2 * Pi * i / n, v = 2 * Pi * j / m;
      double r = 2 + std::cos(u / 2) * std::sin(v) - std::sin(u / 2) * std::sin(2 * v);
      c.P.emplace_back(r * std::cos(u), r * std::sin(u),
        std::sin(u / 2) * std::sin(v) + std::cos(u / 2) * std::sin(2 * v));
    }
  auto id = [&](int i, int j) {
    if (i >= n)
    {
      i -= n;
      j = (m - j % m) % m;
    }
    return i * m + (j % m);
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      c.T.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      c.T.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
}
} // namespace shapes

inline double specialTheta(int k)
{
  const double v[15] = { 60, 59.999999, 1e-9, -1e-9, -5, 61, 90, std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::infinity(), 0.5, 45, 55, 58, 59, 30 };
  return v[k % 15];
}

inline double specialDelta(int k)
{
  const double v[16] = { 0, -1, std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::infinity(), 1e-300, 1e300, 1e3, 1e6, 5e-324, 1, 0.5, 0.1, 0.01, 1e-3,
    1e-4, 2 };
  return v[k % 16];
}

inline int decodeIndex(uint8_t b, int n)
{
  if (b < 250)
    return n > 0 ? b % n : 0;
  const int v[6] = { -1, n, n + 1, std::numeric_limits<int>::max(), std::numeric_limits<int>::min(), -7 };
  return v[b - 250];
}

inline Vec3 bytePoint(Bytes& in, double amplitude)
{
  double x = in.signedUnit(), y = in.signedUnit(), z = in.signedUnit();
  return amplitude * Vec3(x, y, z);
}

// One mutation; returns false when there is nothing left to read.
inline bool mutate(Case& c, Bytes& in)
{
  if (in.done())
    return false;
  const int op = in.next() % 16;
  const int np = static_cast<int>(c.P.size()), nt = static_cast<int>(c.T.size());
  auto pick = [&](int n) { return n > 0 ? in.next() % n : 0; };
  switch (op)
  {
    case 0: // move one point by 10^-a of the size
    {
      int i = pick(np);
      double amp = std::pow(10.0, -(in.next() % 10));
      Vec3 d = bytePoint(in, amp);
      if (np > 0)
        c.P[i] += d;
      break;
    }
    case 1: // move all points a little, deterministic pseudo-random
    {
      double amp = std::pow(10.0, -(in.next() % 10));
      uint32_t s = 2654435761u * (in.next() + 1u);
      for (auto& p : c.P)
        for (int k = 0; k < 3; ++k)
        {
          s = s * 1664525u + 1013904223u;
          p[k] += amp * ((s >> 8) / double(1u << 24) - 0.5);
        }
      break;
    }
    case 2: // duplicate a position (distinct indices, same point)
    {
      int i = pick(np), j = pick(np);
      if (np > 0)
        c.P[i] = c.P[j];
      break;
    }
    case 3: // near duplicate
    {
      int i = pick(np), j = pick(np);
      double amp = std::pow(10.0, -4.0 - in.next() % 12);
      Vec3 d = bytePoint(in, amp);
      if (np > 0)
        c.P[i] = c.P[j] + d;
      break;
    }
    case 4: // collinear: on the line through two other points
    {
      int i = pick(np), j = pick(np), k = pick(np);
      double t = 2.0 * in.signedUnit();
      if (np > 0)
        c.P[i] = c.P[j] + t * (c.P[k] - c.P[j]);
      break;
    }
    case 5: // a non-finite or extreme coordinate
    {
      int i = pick(np), k = in.next() % 3;
      const double v[7] = { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity(), 1e308, -1e308, 5e-324, std::numeric_limits<double>::max() };
      double x = v[in.next() % 7];
      if (np > 0)
        c.P[i][k] = x;
      break;
    }
    case 6: // an unreferenced point
    {
      Vec3 p = bytePoint(in, 2.0);
      if (np < MaxPoints)
        c.P.push_back(p);
      break;
    }
    case 7: // a triangle with arbitrary indices (out of range ones included)
    {
      std::array<int, 3> t = { decodeIndex(in.next(), np), decodeIndex(in.next(), np), decodeIndex(in.next(), np) };
      if (nt < MaxTriangles)
        c.T.push_back(t);
      break;
    }
    case 8: // a duplicate face, same or opposite orientation
    {
      int f = pick(nt);
      bool reversed = in.next() & 1;
      if (nt > 0 && nt < MaxTriangles)
      {
        auto t = c.T[f];
        if (reversed)
          std::swap(t[1], t[2]);
        c.T.push_back(t);
      }
      break;
    }
    case 9: // flip one face's orientation
    {
      int f = pick(nt);
      if (nt > 0)
        std::swap(c.T[f][1], c.T[f][2]);
      break;
    }
    case 10: // delete a face (opens a hole, or leaves a dangling one)
    {
      int f = pick(nt);
      if (nt > 0)
        c.T.erase(c.T.begin() + f);
      break;
    }
    case 11: // a face that repeats a vertex
    {
      int f = pick(nt), k = in.next() % 3;
      if (nt > 0)
        c.T[f][(k + 1) % 3] = c.T[f][k];
      break;
    }
    case 12: // rewire one corner to another point (non-manifold edges and vertices)
    {
      int f = pick(nt), k = in.next() % 3, v = pick(np);
      if (nt > 0)
        c.T[f][k] = v;
      break;
    }
    case 13: // snap every coordinate to a lattice of step 2^-k (exact coplanarity, duplicates)
    {
      double step = std::ldexp(1.0, -(in.next() % 12));
      for (auto& p : c.P)
        for (int k = 0; k < 3; ++k)
          if (std::isfinite(p[k]))
            p[k] = step * std::round(p[k] / step);
      break;
    }
    case 14: // flatten one axis by 10^-k (towards planar and collinear shapes; 0 at k = 17)
    {
      int k = in.next() % 3, e = in.next() % 18;
      double f = e == 17 ? 0.0 : std::pow(10.0, -e);
      for (auto& p : c.P)
        p[k] *= f;
      break;
    }
    case 15: // swap two point ids everywhere
    {
      int i = pick(np), j = pick(np);
      if (np > 0)
      {
        std::swap(c.P[i], c.P[j]);
        for (auto& t : c.T)
          for (int& v : t)
            v = v == i ? j : v == j ? i : v;
      }
      break;
    }
  }
  return true;
}

inline void decodeShape(Case& c, Bytes& in)
{
  c.Shape = in.next() % 14;
  const int a = in.next(), b = in.next();
  switch (c.Shape)
  {
    case 0:
      shapes::tetrahedron(c);
      break;
    case 1:
      shapes::octahedron(c, 1.0);
      break;
    case 2:
      shapes::octahedron(c, std::pow(10.0, -1.0 - a % 6)); // a thin two-sheet shell
      break;
    case 3:
      shapes::cube(c, a & 1);
      break;
    case 4:
      shapes::icosahedron(c);
      break;
    case 5:
      shapes::grid(c, 1 + a % 5, 1 + b % 5, 0.6 * ((a / 5) % 4) / 3.0, (b / 5) % 3);
      break;
    case 6:
      shapes::uvSphere(c, 3 + a % 5, 2 + b % 4);
      break;
    case 7:
      shapes::torus(c, 3 + a % 4, 3 + b % 3, 1.0, 0.2 + 1.2 * ((a / 4) % 8) / 7.0);
      break;
    case 8:
      shapes::moebius(c, 3 + a % 10);
      break;
    case 9:
      shapes::cylinder(c, 3 + a % 6, 1 + b % 3, 0.1 + 3.0 * ((b / 3) % 8) / 7.0);
      break;
    case 10:
      shapes::fan(c, 3 + a % 12, 0.05 + ((b / 2) % 8) * 0.4, b & 1);
      break;
    case 11:
      shapes::klein(c, 3 + a % 4, 3 + b % 4);
      break;
    case 12: // one triangle, or two coincident ones of opposite orientation (a closed "pillow")
      c.P = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(a / 255.0, 0.05 + b / 255.0, 0) };
      c.T = { { 0, 1, 2 } };
      if (b & 1)
        c.T.push_back({ 0, 2, 1 });
      break;
    default: // two triangles sharing an edge, folded by an angle
    {
      double ang = shapes::Pi * a / 255.0;
      c.P = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 0.8, 0),
        Vec3(0.5, 0.8 * std::cos(ang), 0.8 * std::sin(ang)) };
      c.T = { { 0, 1, 2 }, { 1, 0, 3 } };
      break;
    }
  }
  // size and position: a power of two (exact), moderate or extreme, and a translation; 0 bytes mean
  // neither. Applied after the mutations, which work at unit size.
  const int s = in.next(), o = in.next();
  const int k = s - 224;
  const int far[4] = { -900, -600, 600, 900 };
  c.ScaleExponent = s < 224 ? ((s + 20) % 41) - 20 : k < 14 ? -180 + 3 * k : k < 28 ? 140 + 3 * (k - 14) : far[k - 28];
  c.OffsetExponent = o < 192 ? -1 : o - 192;
  while (c.Mutations < 24 && mutate(c, in))
    ++c.Mutations;
  for (auto& p : c.P)
  {
    p = Vec3(std::ldexp(p[0], c.ScaleExponent), std::ldexp(p[1], c.ScaleExponent),
      std::ldexp(p[2], c.ScaleExponent));
    if (c.OffsetExponent >= 0)
      p += std::ldexp(1.0, c.ScaleExponent + c.OffsetExponent) * Vec3(1.0, -0.5, 0.25);
  }
}

inline void decodeRaw(Case& c, Bytes& in)
{
  const int np = in.next() % (MaxPoints + 1);
  for (int i = 0; i < np; ++i)
  {
    double x = (in.next() - 128) / 8.0, y = (in.next() - 128) / 8.0, z = (in.next() - 128) / 8.0;
    c.P.emplace_back(x, y, z);
  }
  const int nt = in.next() % (MaxTriangles + 1);
  for (int f = 0; f < nt; ++f)
    c.T.push_back({ decodeIndex(in.next(), np), decodeIndex(in.next(), np), decodeIndex(in.next(), np) });
}

inline Case decode(const uint8_t* data, size_t size)
{
  Case c;
  Bytes in(data, size);
  const int flags = in.next();
  c.Opt.initialSimplification = flags & 1;
  c.Opt.allowFlips = flags & 2;
  c.Opt.finalRelocation = flags & 4;
  c.Absolute = flags & 8;
  c.DropRepeated = flags & 16;
  c.Twice = flags & 64;
  const int th = in.next();
  c.Opt.minAngle = th <= 240 ? 60.0 * th / 240.0 : specialTheta(th - 241);
  const int de = in.next();
  c.DeltaValue = de < 240 ? std::pow(10.0, -9.0 + 10.0 * de / 239.0) : specialDelta(de - 240);
  c.Opt.simplificationAngleGuard = 60.0 * in.next() / 255.0;
  const int caps = in.next();
  c.VertexCapCode = caps & 15;
  const int opsCode = caps >> 4;
  c.Opt.maxOperations = opsCode < 2 ? 0 : 8LL * (opsCode - 1) * (opsCode - 1);
  {
    const int b = in.next();
    c.Opt.certifyDepth = b % 50 - 5;
    c.Opt.coarsening = (b / 50) % 2 == 0;
    c.Opt.threads = (b / 100) % 2 == 1 ? 2 : 1;
  }
  const int ab = in.next();
  c.AbortAfter = (flags & 128) ? ab % 32 : -1;
  c.TwiceShift = ab / 32 - 4;
  if (flags & 32)
    decodeRaw(c, in);
  else
    decodeShape(c, in);
  if (c.P.size() > static_cast<size_t>(MaxPoints))
    c.P.resize(MaxPoints); // their indices become out of range: the core must reject those faces
  if (c.T.size() > static_cast<size_t>(MaxTriangles))
    c.T.resize(MaxTriangles);
  return c;
}

/// One line for logs and reproducers.
inline std::string describe(const Case& c)
{
  char buf[512];
  std::snprintf(buf, sizeof buf,
    "%s shape %d, %zu points, %zu triangles, %d mutations, scale 2^%d, offset 2^%d; theta %.17g, delta %.17g"
    " (%s), simplify %d, coarsen %d, threads %d, flips %d, final %d, guard %.6g, vertex-cap code %d, max ops %lld, depth %d,"
    " drop-repeated %d, abort-after %d, twice %d (scaled 2^%d)",
    c.Shape < 0 ? "raw" : "shape", c.Shape, c.P.size(), c.T.size(), c.Mutations, c.ScaleExponent,
    c.OffsetExponent, c.Opt.minAngle, c.DeltaValue, c.Absolute ? "absolute" : "relative",
    int(c.Opt.initialSimplification), int(c.Opt.coarsening), c.Opt.threads, int(c.Opt.allowFlips),
    int(c.Opt.finalRelocation),
    c.Opt.simplificationAngleGuard, c.VertexCapCode, c.Opt.maxOperations, c.Opt.certifyDepth,
    int(c.DropRepeated), c.AbortAfter, int(c.Twice), c.TwiceShift);
  return buf;
}
} // namespace fuzz

#endif
