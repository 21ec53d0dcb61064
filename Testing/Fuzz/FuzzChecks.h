// SPDX-License-Identifier: BSD-3-Clause
// Independent checks of a remesh for the fuzz target. Nothing here calls the core: own edge counting,
// fans, orientation, point-triangle distance (a frame on the longest edge, then the edges), angles (a
// half-angle formula, not the core's atan2 of cross and dot), crossings (a barycentric solve). Geometry
// is evaluated on copies scaled by a power of two (exact), so huge and tiny inputs neither overflow
// nor underflow here.
#ifndef FuzzChecks_h
#define FuzzChecks_h

#include "FuzzCase.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

namespace fuzz
{
// ---- topology --------------------------------------------------------------------------------------
struct Topology
{
  bool manifold = true;
  std::string why;  // first reason it is not
  std::vector<std::pair<int, int>> nonManifoldEdges; // (point ids, sorted) with more than two faces
  std::vector<int> nonManifoldVertices;              // points whose faces form several fans
  int vertices = 0; // referenced
  int edges = 0, faces = 0, boundaryEdges = 0, boundaryLoops = 0, components = 0;
  bool orientable = true;
  int euler() const { return vertices - edges + faces; }
};

class UnionFind
{
public:
  explicit UnionFind(int n)
    : Parent(n)
  {
    std::iota(Parent.begin(), Parent.end(), 0);
  }
  int find(int a)
  {
    while (Parent[a] != a)
      a = Parent[a] = Parent[Parent[a]];
    return a;
  }
  void unite(int a, int b) { Parent[find(a)] = find(b); }

private:
  std::vector<int> Parent;
};

/// Faces must have three distinct, valid indices (the caller checks that first).
inline Topology analyze(const Tris& T)
{
  Topology t;
  t.faces = static_cast<int>(T.size());
  std::map<std::pair<int, int>, std::vector<int>> edgeFaces; // undirected edge -> faces
  std::set<int> verts;
  for (int f = 0; f < t.faces; ++f)
    for (int k = 0; k < 3; ++k)
    {
      int a = T[f][k], b = T[f][(k + 1) % 3];
      verts.insert(a);
      edgeFaces[{ std::min(a, b), std::max(a, b) }].push_back(f);
    }
  t.vertices = static_cast<int>(verts.size());
  t.edges = static_cast<int>(edgeFaces.size());
  for (const auto& e : edgeFaces)
  {
    if (e.second.size() > 2)
    {
      if (t.manifold)
        t.why = "edge " + std::to_string(e.first.first) + "-" + std::to_string(e.first.second) + " has " +
          std::to_string(e.second.size()) + " faces";
      t.manifold = false;
      t.nonManifoldEdges.push_back(e.first);
    }
    if (e.second.size() == 1)
      ++t.boundaryEdges;
  }
  // a face using one undirected edge twice (only possible with repeated indices) is excluded by the caller
  // fans: around each vertex, faces joined across edges incident to the vertex must form one piece
  std::map<int, std::vector<int>> vertexFaces;
  for (int f = 0; f < t.faces; ++f)
    for (int v : T[f])
      vertexFaces[v].push_back(f);
  for (const auto& vf : vertexFaces)
  {
    const int v = vf.first;
    const auto& fs = vf.second;
    std::map<int, int> local;
    for (size_t i = 0; i < fs.size(); ++i)
      local[fs[i]] = static_cast<int>(i);
    UnionFind uf(static_cast<int>(fs.size()));
    for (int f : fs)
      for (int w : T[f])
      {
        if (w == v)
          continue;
        auto it = edgeFaces.find({ std::min(v, w), std::max(v, w) });
        for (int g : it->second)
          uf.unite(local[f], local[g]);
      }
    int pieces = 0;
    for (size_t i = 0; i < fs.size(); ++i)
      pieces += uf.find(static_cast<int>(i)) == static_cast<int>(i);
    if (pieces > 1)
    {
      if (t.manifold)
        t.why = "vertex " + std::to_string(v) + " has " + std::to_string(pieces) + " fans";
      t.manifold = false;
      t.nonManifoldVertices.push_back(v);
    }
  }
  // components (faces joined across edges, non-manifold ones too) and orientability (breadth-first
  // orientation propagation across manifold edges; meaningful for a manifold)
  UnionFind comp(t.faces);
  for (const auto& e : edgeFaces)
    for (size_t i = 1; i < e.second.size(); ++i)
      comp.unite(e.second[0], e.second[i]);
  for (int f = 0; f < t.faces; ++f)
    t.components += comp.find(f) == f;
  std::vector<int> sign(t.faces, 0); // +1 keep, -1 reversed, 0 unvisited
  auto traverses = [&](int f, int a, int b) { // does face f, as given, go a -> b?
    for (int k = 0; k < 3; ++k)
      if (T[f][k] == a && T[f][(k + 1) % 3] == b)
        return true;
    return false;
  };
  for (int s = 0; s < t.faces; ++s)
  {
    if (sign[s] != 0)
      continue;
    sign[s] = 1;
    std::vector<int> queue{ s };
    for (size_t qi = 0; qi < queue.size(); ++qi)
    {
      const int f = queue[qi];
      for (int k = 0; k < 3; ++k)
      {
        const int a = T[f][k], b = T[f][(k + 1) % 3];
        const auto& fs = edgeFaces[{ std::min(a, b), std::max(a, b) }];
        if (fs.size() != 2)
          continue;
        const int g = fs[0] == f ? fs[1] : fs[0];
        // oriented f goes a->b (sign +1) or b->a; a consistent g must go the other way
        const bool fForward = sign[f] == 1;
        const bool gForward = traverses(g, a, b); // g as given goes a -> b
        const int want = (gForward == fForward) ? -1 : 1;
        if (sign[g] == 0)
        {
          sign[g] = want;
          queue.push_back(g);
        }
        else if (sign[g] != want)
          t.orientable = false;
      }
    }
  }
  // boundary loops: with manifold vertices every boundary vertex has two boundary edges (otherwise
  // these are the connected pieces of the boundary)
  UnionFind bl(static_cast<int>(verts.empty() ? 0 : *verts.rbegin() + 1));
  std::set<int> bverts;
  for (const auto& e : edgeFaces)
    if (e.second.size() == 1)
    {
      bl.unite(e.first.first, e.first.second);
      bverts.insert(e.first.first);
      bverts.insert(e.first.second);
    }
  for (int v : bverts)
    t.boundaryLoops += bl.find(v) == v;
  return t;
}

// ---- geometry on power-of-two scaled copies ----------------------------------------------------------
/// Exponent e such that 2^-e * max |finite coordinate| lies in [0.5, 1) (0 if all are zero).
inline int scaleExponent(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
  // (finite coordinates only: an unreferenced input point may be infinite, and frexp of infinity
  // would leave the exponent at 0, the coordinates unscaled and the rounding slack absolute)
  double m = 0;
  for (const auto* s : { &a, &b })
    for (const auto& p : *s)
      for (int k = 0; k < 3; ++k)
        if (std::isfinite(p[k]))
          m = std::max(m, std::abs(p[k]));
  if (!(m > 0))
    return 0;
  int e;
  std::frexp(m, &e);
  return e;
}

inline std::vector<Vec3> scaled(const std::vector<Vec3>& P, int e)
{
  std::vector<Vec3> out;
  out.reserve(P.size());
  for (const auto& p : P)
    out.emplace_back(std::ldexp(p[0], -e), std::ldexp(p[1], -e), std::ldexp(p[2], -e));
  return out;
}

inline double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  double t = 0;
  if (l2 > 0)
    t = std::min(1.0, std::max(0.0, (p - a).dot(d) / l2));
  return (p - (a + t * d)).norm();
}

/// Distance from p to triangle (a, b, c), backward stable also for needles and caps: an orthonormal
/// frame on the longest edge (u along it, v towards the third corner by two Gram-Schmidt passes, n
/// normal), the inside test in that plane, and the nearest edge when outside. The result is the exact
/// distance to a triangle within a few ulps of the longest edge of this one, which a Gram system or a
/// cross-product normal would not give for thin triangles (their error grows like 1 / sin(angle)).
inline double triangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double edges = std::min({ segmentDistance(p, a, b), segmentDistance(p, b, c), segmentDistance(p, c, a) });
  // the longest edge first: (o, q) with the third corner r
  const double lab = (b - a).squaredNorm(), lbc = (c - b).squaredNorm(), lca = (a - c).squaredNorm();
  const Vec3 *o = &a, *q = &b, *r = &c;
  if (lbc >= lab && lbc >= lca)
    o = &b, q = &c, r = &a;
  else if (lca >= lab && lca >= lbc)
    o = &c, q = &a, r = &b;
  const Vec3 oq = *q - *o;
  const double len = oq.norm();
  if (!(len > 0))
    return edges;
  const Vec3 u = oq / len;
  Vec3 h = (*r - *o) - ((*r - *o).dot(u)) * u;
  h -= h.dot(u) * u;
  const double width = h.norm();
  if (!(width > 0))
    return edges;
  const Vec3 v = h / width;
  Vec3 n = u.cross(v);
  n /= n.norm();
  // plane coordinates: o = (0, 0), q = (len, 0), r = (rx, ry) with ry > 0; p = (x, y) at height z
  const Vec3 w = p - *o, wr = *r - *o;
  const double x = w.dot(u), y = w.dot(v), z = w.dot(n);
  const double rx = wr.dot(u), ry = wr.dot(v);
  const double sideQR = (rx - len) * (y - 0) - ry * (x - len); // left of q -> r
  const double sideRO = (0 - rx) * (y - ry) - (0 - ry) * (x - rx); // left of r -> o
  if (y >= 0 && sideQR >= 0 && sideRO >= 0)
    return std::min(edges, std::abs(z));
  return edges;
}

inline double meshDistance(const Vec3& p, const std::vector<Vec3>& P, const Tris& T)
{
  double d = std::numeric_limits<double>::infinity();
  for (const auto& t : T)
    d = std::min(d, triangleDistance(p, P[t[0]], P[t[1]], P[t[2]]));
  return d;
}

/// Largest distance from samples of A (corners, a barycentric grid of n steps, centroid) to B.
inline double sampledOneSided(
  const std::vector<Vec3>& PA, const Tris& TA, const std::vector<Vec3>& PB, const Tris& TB, int n)
{
  double worst = 0;
  for (const auto& t : TA)
  {
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
      {
        const double u = double(i) / n, v = double(j) / n;
        const Vec3 x = (1 - u - v) * PA[t[0]] + u * PA[t[1]] + v * PA[t[2]];
        worst = std::max(worst, meshDistance(x, PB, TB));
      }
    worst = std::max(worst, meshDistance((PA[t[0]] + PA[t[1]] + PA[t[2]]) / 3.0, PB, TB));
  }
  return worst;
}

/// Angle at a in degrees by the half-angle form 2 atan2(|u' - v'|, |u' + v'|) of the unit vectors (long
/// double); the edge vectors are the same double differences the core takes. 0 for a zero edge.
inline double cornerAngle(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 u = b - a, v = c - a;
  const double mu = u.cwiseAbs().maxCoeff(), mv = v.cwiseAbs().maxCoeff();
  if (!(mu > 0) || !(mv > 0))
    return 0;
  long double U[3], V[3], nu = 0, nv = 0;
  for (int k = 0; k < 3; ++k)
  {
    U[k] = static_cast<long double>(u[k]) / mu;
    V[k] = static_cast<long double>(v[k]) / mv;
    nu += U[k] * U[k];
    nv += V[k] * V[k];
  }
  nu = std::sqrt(nu);
  nv = std::sqrt(nv);
  long double dm = 0, dp = 0;
  for (int k = 0; k < 3; ++k)
  {
    const long double x = U[k] / nu, y = V[k] / nv;
    dm += (x - y) * (x - y);
    dp += (x + y) * (x + y);
  }
  const long double pi = 3.141592653589793238462643383279502884L;
  return static_cast<double>(2.0L * std::atan2(std::sqrt(dm), std::sqrt(dp)) * 180.0L / pi);
}

inline double faceAngle(const std::vector<Vec3>& P, const std::array<int, 3>& t)
{
  return std::min({ cornerAngle(P[t[0]], P[t[1]], P[t[2]]), cornerAngle(P[t[1]], P[t[2]], P[t[0]]),
    cornerAngle(P[t[2]], P[t[0]], P[t[1]]) });
}

// Proper crossing of segment [p, q] through the interior of triangle (a, b, c), decided with margins
// (barycentric solve of p + s (q - p) = a + u (b - a) + v (c - a)).
inline bool segmentCrosses(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  const Vec3 n = e1.cross(e2);
  const double denom = -d.dot(n);
  const double scale = d.norm() * n.norm();
  if (!(std::abs(denom) > 1e-6 * scale))
    return false; // (nearly) parallel or degenerate: left alone, as the core does with coplanar pairs
  const Vec3 w = p - a;
  const double s = w.dot(n) / denom;
  const double u = -d.dot(w.cross(e2)) / denom, v = -d.dot(e1.cross(w)) / denom;
  const double m = 1e-7;
  return s > m && s < 1 - m && u > m && v > m && u + v < 1 - m;
}

/// Distance between segments [p, q] and [a, b] (clamped closest parameters, both ways).
inline double segmentSegmentDistance(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b)
{
  const Vec3 d1 = q - p, d2 = b - a, r = p - a;
  const double aa = d1.squaredNorm(), ee = d2.squaredNorm(), f = d2.dot(r);
  if (!(aa > 0) || !(ee > 0))
    return std::min({ segmentDistance(p, a, b), segmentDistance(q, a, b), segmentDistance(a, p, q),
      segmentDistance(b, p, q) });
  const double c = d1.dot(r), bb = d1.dot(d2), den = aa * ee - bb * bb;
  double s = den > 1e-12 * aa * ee ? std::min(1.0, std::max(0.0, (bb * f - c * ee) / den)) : 0.0;
  double t = (bb * s + f) / ee;
  if (t < 0)
  {
    t = 0;
    s = std::min(1.0, std::max(0.0, -c / aa));
  }
  else if (t > 1)
  {
    t = 1;
    s = std::min(1.0, std::max(0.0, (bb - c) / aa));
  }
  const double direct = (p + s * d1 - (a + t * d2)).norm();
  // the endpoint distances guard the (nearly) parallel case, where the parameters above are arbitrary
  return std::min({ direct, segmentDistance(p, a, b), segmentDistance(q, a, b), segmentDistance(a, p, q),
    segmentDistance(b, p, q) });
}

/// Does segment [p, q] meet triangle (a, b, c) or come within tol of it? A transversal segment meets
/// it if its crossing point lies in the closed triangle (with a relative margin); otherwise the
/// distance is that of the endpoints to the triangle or of the segment to the triangle's edges.
inline bool segmentNearTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, double tol)
{
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  const Vec3 n = e1.cross(e2);
  const double denom = -d.dot(n);
  if (std::abs(denom) > 1e-6 * d.norm() * n.norm())
  {
    const Vec3 w = p - a;
    const double s = w.dot(n) / denom;
    const double u = -d.dot(w.cross(e2)) / denom, v = -d.dot(e1.cross(w)) / denom;
    const double m = 1e-6;
    if (s >= -m && s <= 1 + m && u >= -m && v >= -m && u + v <= 1 + m)
      return true;
  }
  return std::min({ triangleDistance(p, a, b, c), triangleDistance(q, a, b, c), segmentSegmentDistance(p, q, a, b),
           segmentSegmentDistance(p, q, b, c), segmentSegmentDistance(p, q, c, a) }) <= tol;
}

/// How many pairs of faces of the soup meet or come within tol anywhere but where they must (their
/// shared vertex or edge): crossing, touching, folded flat onto each other (`stopAtOne`: 1 at the
/// first). An input without such a pair is "clean"; only then does a crossing of the output prove
/// that an operator made it, since midpoint splits can turn an input's touching pair into sub-faces
/// that cross properly.
/// `onlyShared` >= 0: only pairs with that many shared vertices (2: faces of one edge folded flat).
inline int touchingPairs(
  const std::vector<Vec3>& P, const Tris& T, double tol, bool stopAtOne = true, int onlyShared = -1)
{
  int found = 0;
  for (size_t i = 0; i < T.size(); ++i)
    for (size_t j = i + 1; j < T.size(); ++j)
    {
      const auto &A = T[i], &B = T[j];
      int sa[3] = { -1, -1, -1 }; // for each corner of A, the corner of B with the same vertex
      int shared = 0;
      for (int x = 0; x < 3; ++x)
        for (int y = 0; y < 3; ++y)
          if (A[x] == B[y])
          {
            sa[x] = y;
            ++shared;
          }
      auto near = [&](const std::array<int, 3>& S, const std::array<int, 3>& U, int k, double from) {
        // edge k of S (from its start at fraction `from`) against triangle U
        const Vec3 p = P[S[k]] + from * (P[S[(k + 1) % 3]] - P[S[k]]);
        return segmentNearTriangle(p, P[S[(k + 1) % 3]], P[U[0]], P[U[1]], P[U[2]], tol);
      };
      bool touch = false;
      if (onlyShared >= 0 && shared != onlyShared)
        continue;
      if (shared == 0)
      {
        for (int k = 0; k < 3 && !touch; ++k)
          touch = near(A, B, k, 0) || near(B, A, k, 0);
      }
      else if (shared == 1)
      {
        int oa = 0;
        while (sa[oa] < 0)
          ++oa;
        const int ob = sa[oa];
        // opposite edges whole; incident edges from 0.1% away from the shared vertex, both directions
        touch = near(A, B, (oa + 1) % 3, 0) || near(B, A, (ob + 1) % 3, 0);
        for (int side = 0; side < 2 && !touch; ++side)
        {
          const auto &S = side ? B : A, &U = side ? A : B;
          const int o = side ? ob : oa;
          const Vec3 &O = P[S[o]], &e1 = P[S[(o + 1) % 3]], &e2 = P[S[(o + 2) % 3]];
          touch = segmentNearTriangle(O + 1e-3 * (e1 - O), e1, P[U[0]], P[U[1]], P[U[2]], tol) ||
            segmentNearTriangle(O + 1e-3 * (e2 - O), e2, P[U[0]], P[U[1]], P[U[2]], tol);
        }
      }
      else if (shared == 2)
      {
        // folded flat: an apex on the other face
        int ax = 0, by = 0;
        while (sa[ax] >= 0)
          ++ax;
        bool used[3] = { false, false, false };
        for (int x = 0; x < 3; ++x)
          if (sa[x] >= 0)
            used[sa[x]] = true;
        while (used[by])
          ++by;
        touch = triangleDistance(P[A[ax]], P[B[0]], P[B[1]], P[B[2]]) <= tol ||
          triangleDistance(P[B[by]], P[A[0]], P[A[1]], P[A[2]]) <= tol;
      }
      else
        touch = true; // the same three vertices twice: two faces on top of each other
      if (touch)
      {
        ++found;
        if (stopAtOne)
          return found;
      }
    }
  return found;
}

/// Pairs of faces that share at most one vertex index and cross properly (boxes swept along x first).
/// An edge from the shared vertex starts at a corner of the other face, which is not a proper crossing.
inline int crossingPairs(const std::vector<Vec3>& P, const Tris& T)
{
  struct Box
  {
    double Lo[3], Hi[3];
    int F;
  };
  std::vector<Box> boxes;
  boxes.reserve(T.size());
  for (size_t f = 0; f < T.size(); ++f)
  {
    Box b;
    b.F = static_cast<int>(f);
    for (int k = 0; k < 3; ++k)
    {
      b.Lo[k] = std::min({ P[T[f][0]][k], P[T[f][1]][k], P[T[f][2]][k] });
      b.Hi[k] = std::max({ P[T[f][0]][k], P[T[f][1]][k], P[T[f][2]][k] });
    }
    boxes.push_back(b);
  }
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.Lo[0] < b.Lo[0]; });
  int n = 0;
  for (size_t i = 0; i < boxes.size(); ++i)
    for (size_t j = i + 1; j < boxes.size() && boxes[j].Lo[0] <= boxes[i].Hi[0]; ++j)
    {
      const Box &a = boxes[i], &b = boxes[j];
      if (a.Lo[1] > b.Hi[1] || b.Lo[1] > a.Hi[1] || a.Lo[2] > b.Hi[2] || b.Lo[2] > a.Hi[2])
        continue;
      const auto &ti = T[a.F], &tj = T[b.F];
      int shared = 0;
      for (int u : ti)
        for (int v : tj)
          shared += u == v;
      if (shared >= 2)
        continue; // faces of one edge: the core's fold-over test, not its crossing test, covers them
      bool hit = false;
      for (int k = 0; k < 3 && !hit; ++k)
        hit = segmentCrosses(P[ti[k]], P[ti[(k + 1) % 3]], P[tj[0]], P[tj[1]], P[tj[2]]) ||
          segmentCrosses(P[tj[k]], P[tj[(k + 1) % 3]], P[ti[0]], P[ti[1]], P[ti[2]]);
      n += hit;
    }
  return n;
}
} // namespace fuzz

#endif
