// SPDX-License-Identifier: BSD-3-Clause
// Small hand-built and generated meshes for the core tests (no VTK).
#ifndef TestMeshes_h
#define TestMeshes_h

#include "ebrMesh.h"

#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace testmeshes
{
using ebr::Vec3;
using Tris = std::vector<std::array<int, 3>>;

struct Soup
{
  std::vector<Vec3> P;
  Tris T;
};

inline Soup tetrahedron()
{
  return { { Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1) },
    { { 0, 1, 2 }, { 0, 3, 1 }, { 0, 2, 3 }, { 1, 3, 2 } } };
}

inline Soup octahedron()
{
  return { { Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1) },
    { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 },
      { 0, 3, 5 } } };
}

/// Icosahedron subdivided `level` times, projected to the unit sphere.
inline Soup icosphere(int level)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Soup s;
  s.P = { Vec3(-1, t, 0), Vec3(1, t, 0), Vec3(-1, -t, 0), Vec3(1, -t, 0), Vec3(0, -1, t), Vec3(0, 1, t),
    Vec3(0, -1, -t), Vec3(0, 1, -t), Vec3(t, 0, -1), Vec3(t, 0, 1), Vec3(-t, 0, -1), Vec3(-t, 0, 1) };
  s.T = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 },
    { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 },
    { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (auto& p : s.P)
    p.normalize();
  for (int l = 0; l < level; ++l)
  {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int a, int b) {
      auto k = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(k);
      if (it != mid.end())
        return it->second;
      s.P.push_back((s.P[a] + s.P[b]).normalized());
      int id = static_cast<int>(s.P.size()) - 1;
      mid[k] = id;
      return id;
    };
    Tris nt;
    for (const auto& f : s.T)
    {
      int a = m(f[0], f[1]), b = m(f[1], f[2]), c = m(f[2], f[0]);
      nt.push_back({ f[0], a, c });
      nt.push_back({ f[1], b, a });
      nt.push_back({ f[2], c, b });
      nt.push_back({ a, b, c });
    }
    s.T = nt;
  }
  return s;
}

/// UV sphere: needle triangles at the poles.
inline Soup uvSphere(int nTheta, int nPhi, bool closed = true)
{
  Soup s;
  const double pi = 3.14159265358979323846;
  const int rings = closed ? nPhi - 1 : nPhi / 2; // interior rings (hemisphere when open)
  s.P.push_back(Vec3(0, 0, 1));
  for (int r = 1; r <= rings; ++r)
  {
    double ph = pi * r / nPhi;
    for (int i = 0; i < nTheta; ++i)
    {
      double th = 2 * pi * i / nTheta;
      s.P.push_back(Vec3(std::sin(ph) * std::cos(th), std::sin(ph) * std::sin(th), std::cos(ph)));
    }
  }
  auto ring = [&](int r, int i) { return 1 + (r - 1) * nTheta + (i % nTheta); };
  for (int i = 0; i < nTheta; ++i)
    s.T.push_back({ 0, ring(1, i), ring(1, i + 1) });
  for (int r = 1; r < rings; ++r)
    for (int i = 0; i < nTheta; ++i)
    {
      s.T.push_back({ ring(r, i), ring(r + 1, i), ring(r + 1, i + 1) });
      s.T.push_back({ ring(r, i), ring(r + 1, i + 1), ring(r, i + 1) });
    }
  if (closed)
  {
    s.P.push_back(Vec3(0, 0, -1));
    int south = static_cast<int>(s.P.size()) - 1;
    for (int i = 0; i < nTheta; ++i)
      s.T.push_back({ south, ring(rings, i + 1), ring(rings, i) });
  }
  return s;
}

/// Planar n x m grid of unit squares, each split along a diagonal: an open disc.
inline Soup grid(int n, int m)
{
  Soup s;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i)
      s.P.push_back(Vec3(i, j, 0));
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i)
    {
      s.T.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      s.T.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  return s;
}

/// Moebius strip with n segments across its length (non-orientable, one boundary loop).
inline Soup moebius(int n)
{
  Soup s;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < n; ++i)
  {
    double u = 2 * pi * i / n;
    for (double w : { -0.3, 0.3 })
    {
      double r = 1 + w * std::cos(u / 2);
      s.P.push_back(Vec3(r * std::cos(u), r * std::sin(u), w * std::sin(u / 2)));
    }
  }
  for (int i = 0; i < n; ++i)
  {
    int a = 2 * i, b = 2 * i + 1;
    int c, d;
    if (i + 1 < n)
    {
      c = 2 * (i + 1);
      d = 2 * (i + 1) + 1;
    }
    else
    {
      // the half twist: the strip comes back with its sides swapped
      c = 1;
      d = 0;
    }
    s.T.push_back({ a, c, d });
    s.T.push_back({ a, d, b });
  }
  return s;
}

inline int eulerCharacteristic(const ebr::Mesh& m)
{
  return m.numVertices() - m.numEdges() + m.numFaces();
}

inline int boundaryLoops(const ebr::Mesh& m)
{
  std::vector<char> seen(m.halfedgeCapacity(), 0);
  int loops = 0;
  for (int h = 0; h < m.halfedgeCapacity(); ++h)
  {
    if (m.isDeletedEdge(h >> 1) || !m.isBoundaryHalfedge(h) || seen[h])
      continue;
    ++loops;
    int g = h;
    do
    {
      seen[g] = 1;
      g = m.next(g);
    } while (g != h);
  }
  return loops;
}
} // namespace testmeshes

#endif
