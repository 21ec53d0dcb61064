// SPDX-License-Identifier: BSD-3-Clause
//
// Building the half-edge mesh from a triangle list: Mesh::fromTriangles() and its steps
//  1. dropRepeatedVertexFaces()  triangles that repeat a point are left out (counted);
//  2. findEdgeNeighbours()       the faces across each edge; more than two: a non-manifold edge,
//                                refused, or cut (no face is a neighbour across it);
//  3. orientComponents()         one orientation per component, the majority's;
//     findCuts()                 edges whose two faces still disagree (seams of non-orientable
//                                surfaces), and the non-manifold edges;
//  4. findVertexCopies()         the fans around each point; several fans even across the
//                                non-manifold edges: a non-manifold vertex, refused or cut; a cut
//                                splits a point into copies;
//  5. Mesh::buildVertices()      one vertex per (point, copy), copies linked in a ring, the
//                                vertices on a cut and of points with several copies locked;
//  6. Mesh::buildHalfedges()     edges and faces; linkBoundaries() the boundary loops.
// (The sorts are counting sorts on a point id first: sortByLeadingKey.)
#include "ebrMesh.h"

#include <algorithm>
#include <numeric>
#include <sstream>

namespace ebr
{
int dropRepeatedVertexFaces(std::vector<std::array<int, 3>>& tris)
{
  size_t w = 0;
  for (size_t i = 0; i < tris.size(); ++i)
  {
    const auto& t = tris[i];
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
      tris[w++] = t;
  }
  int removed = static_cast<int>(tris.size() - w);
  tris.resize(w);
  return removed;
}

namespace
{
using Triangles = std::vector<std::array<int, 3>>;
struct UnionFind
{
  std::vector<int> Parent;
  explicit UnionFind(int n)
    : Parent(n)
  {
    std::iota(Parent.begin(), Parent.end(), 0);
  }
  int find(int x)
  {
    while (Parent[x] != x)
    {
      Parent[x] = Parent[Parent[x]];
      x = Parent[x];
    }
    return x;
  }
  void unite(int a, int b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
    {
      // smaller root wins: keeps the result independent of the order of unions
      if (a < b)
        Parent[b] = a;
      else
        Parent[a] = b;
    }
  }
};

struct EdgeUse
{
  int A, B; // sorted vertex ids
  int Face, Corner;
  bool operator<(const EdgeUse& o) const
  {
    if (A != o.A)
      return A < o.A;
    if (B != o.B)
      return B < o.B;
    if (Face != o.Face)
      return Face < o.Face;
    return Corner < o.Corner;
  }
};

// Every (face, corner edge) with its sorted ends, sorted: the uses of one edge are consecutive.
std::vector<EdgeUse> sortedEdgeUses(const Triangles& tris, int np)
{
  const int nf = static_cast<int>(tris.size());
  std::vector<EdgeUse> uses;
  uses.reserve(3 * tris.size());
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
    {
      int a = tris[f][k], b = tris[f][(k + 1) % 3];
      uses.push_back({ std::min(a, b), std::max(a, b), f, k });
    }
  sortByLeadingKey(uses, np, [](const EdgeUse& u) { return u.A; });
  return uses;
}

// 2. Edge uses, sorted: edges with more than two faces are non-manifold, and have no neighbours.
// across[3 f + k]: the (face, corner edge) across edge k of face f, or Invalid.
bool findEdgeNeighbours(const Triangles& tris, int np, std::vector<int>& across, Mesh::NonManifold policy,
  Mesh::BuildReport& rep)
{
  const int nf = static_cast<int>(tris.size());
  const std::vector<EdgeUse> uses = sortedEdgeUses(tris, np);
  across.assign(3 * nf, Invalid);
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i;
    while (j < uses.size() && uses[j].A == uses[i].A && uses[j].B == uses[i].B)
      ++j;
    if (j - i > 2)
    {
      if (rep.nonManifoldEdges == 0)
      {
        rep.exampleEdge[0] = uses[i].A;
        rep.exampleEdge[1] = uses[i].B;
      }
      ++rep.nonManifoldEdges;
    }
    else if (j - i == 2)
    {
      across[3 * uses[i].Face + uses[i].Corner] = 3 * uses[i + 1].Face + uses[i + 1].Corner;
      across[3 * uses[i + 1].Face + uses[i + 1].Corner] = 3 * uses[i].Face + uses[i].Corner;
    }
    i = j;
  }
  if (rep.nonManifoldEdges > 0 && policy == Mesh::NonManifold::Refuse)
  {
    std::ostringstream s;
    s << rep.nonManifoldEdges << " non-manifold edge(s) (more than two faces share an edge), e.g. the edge"
      << " between points " << rep.exampleEdge[0] << " and " << rep.exampleEdge[1];
    rep.ok = false;
    rep.message = s.str();
    return false;
  }
  return true;
}

// 3. Consistent orientation, breadth first from the lowest unvisited face of each component, then
//    the majority's orientation (ties: the seed's). An edge whose two faces cannot agree becomes a
//    seam (only on non-orientable surfaces).
void orientComponents(Triangles& tris, const std::vector<int>& across, Mesh::BuildReport& rep)
{
  const int nf = static_cast<int>(tris.size());
  std::vector<int8_t> flipped(nf, -1);
  auto directed = [&](int f, int k, int& a, int& b) {
    a = tris[f][k];
    b = tris[f][(k + 1) % 3];
    if (flipped[f] == 1)
      std::swap(a, b);
  };
  std::vector<int> queue;
  for (int seed = 0; seed < nf; ++seed)
  {
    if (flipped[seed] != -1)
      continue;
    flipped[seed] = 0;
    queue.assign(1, seed);
    for (size_t qi = 0; qi < queue.size(); ++qi)
    {
      int f = queue[qi];
      for (int k = 0; k < 3; ++k)
      {
        int other = across[3 * f + k];
        if (other == Invalid)
          continue;
        int g = other / 3, m = other % 3;
        int a, b;
        directed(f, k, a, b);
        int ga = tris[g][m]; // raw direction of g along the edge is ga -> next
        bool sameRaw = (ga == a);
        int8_t want = sameRaw ? 1 : 0;
        if (flipped[g] == -1)
        {
          flipped[g] = want;
          queue.push_back(g);
        }
      }
    }
    // Keep the orientation most faces of the component already have: the seed face alone must not
    // turn a surface inside out. Reversing a whole component keeps it consistent.
    size_t reversed = 0;
    for (int f : queue)
      reversed += flipped[f] == 1 ? 1 : 0;
    if (2 * reversed > queue.size())
      for (int f : queue)
        flipped[f] = static_cast<int8_t>(1 - flipped[f]);
  }
  for (int f = 0; f < nf; ++f)
  {
    if (flipped[f] == 1)
    {
      ++rep.reorientedFaces;
      std::swap(tris[f][1], tris[f][2]);
    }
  }
}

// The cuts, per (face, corner edge): 1 on a seam, an edge whose two (now oriented) faces traverse it
// in the same direction; 2 on a non-manifold edge. The edge neighbours are found anew for the
// oriented faces. nonManifoldUses: the uses of each non-manifold edge, consecutive, each group
// ended by Invalid.
std::vector<uint8_t> findCuts(const Triangles& tris, int np, std::vector<int>& across,
  std::vector<int>& nonManifoldUses, Mesh::BuildReport& rep)
{
  const int nf = static_cast<int>(tris.size());
  std::vector<uint8_t> cut(3 * nf, 0);
  const std::vector<EdgeUse> uses = sortedEdgeUses(tris, np);
  std::fill(across.begin(), across.end(), Invalid);
  for (size_t i = 0; i < uses.size();)
  {
    size_t j = i;
    while (j < uses.size() && uses[j].A == uses[i].A && uses[j].B == uses[i].B)
      ++j;
    if (j - i == 2)
    {
      int f = uses[i].Face, k = uses[i].Corner, g = uses[i + 1].Face, m = uses[i + 1].Corner;
      across[3 * f + k] = 3 * g + m;
      across[3 * g + m] = 3 * f + k;
      if (tris[f][k] == tris[g][m]) // same direction: orientation conflict
      {
        cut[3 * f + k] = cut[3 * g + m] = 1;
        ++rep.seamEdges;
      }
    }
    else if (j - i > 2)
    {
      for (size_t u = i; u < j; ++u)
      {
        cut[3 * uses[u].Face + uses[u].Corner] = 2;
        nonManifoldUses.push_back(3 * uses[u].Face + uses[u].Corner);
      }
      nonManifoldUses.push_back(Invalid);
    }
    i = j;
  }
  return cut;
}

// Whether two triangles have the same three points (in any order).
bool repeatsATriangle(const Triangles& tris)
{
  std::vector<std::array<int, 3>> keys(tris);
  for (auto& k : keys)
    std::sort(k.begin(), k.end());
  std::sort(keys.begin(), keys.end());
  return std::adjacent_find(keys.begin(), keys.end()) != keys.end();
}

// 4. Vertex fans: corners joined across manifold, non-seam edges form one vertex copy. Joining
//    across seams and non-manifold edges too tells pinched (non-manifold) vertices apart from cut
//    ones.
bool findVertexCopies(const Triangles& tris, int np, const std::vector<int>& across,
  const std::vector<uint8_t>& cut, const std::vector<int>& nonManifoldUses, Mesh::NonManifold policy,
  UnionFind& copies, Mesh::BuildReport& rep)
{
  const int nf = static_cast<int>(tris.size());
  UnionFind fans(3 * nf);
  for (int f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      int other = across[3 * f + k];
      if (other == Invalid || other < 3 * f + k)
        continue;
      int g = other / 3, m = other % 3;
      int a = tris[f][k], b = tris[f][(k + 1) % 3];
      // corners of a and b in g
      int ga = (tris[g][m] == a) ? m : (m + 1) % 3;
      int gb = (tris[g][m] == b) ? m : (m + 1) % 3;
      int fa = k, fb = (k + 1) % 3;
      fans.unite(3 * f + fa, 3 * g + ga);
      fans.unite(3 * f + fb, 3 * g + gb);
      if (!cut[3 * f + k])
      {
        copies.unite(3 * f + fa, 3 * g + ga);
        copies.unite(3 * f + fb, 3 * g + gb);
      }
    }
  }
  // the faces of a non-manifold edge meet at both of its points
  for (size_t i = 0; i < nonManifoldUses.size();)
  {
    const int first = nonManifoldUses[i];
    const int a = tris[first / 3][first % 3];
    auto cornerOf = [&](int use, int point) {
      const int f = use / 3, k = use % 3;
      return 3 * f + (tris[f][k] == point ? k : (k + 1) % 3);
    };
    const int b = tris[first / 3][(first % 3 + 1) % 3];
    for (++i; nonManifoldUses[i] != Invalid; ++i)
    {
      fans.unite(cornerOf(first, a), cornerOf(nonManifoldUses[i], a));
      fans.unite(cornerOf(first, b), cornerOf(nonManifoldUses[i], b));
    }
    ++i;
  }
  // count fans per input vertex
  {
    std::vector<std::pair<int, int>> vf; // (vertex, fan root)
    vf.reserve(3 * nf);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k)
        vf.emplace_back(tris[f][k], fans.find(3 * f + k));
    sortByLeadingKey(vf, np, [](const std::pair<int, int>& x) { return x.first; });
    vf.erase(std::unique(vf.begin(), vf.end()), vf.end());
    for (size_t i = 1; i < vf.size(); ++i)
    {
      if (vf[i].first == vf[i - 1].first && (i < 2 || vf[i - 2].first != vf[i].first))
      {
        if (rep.nonManifoldVertices == 0)
          rep.exampleVertex = vf[i].first;
        ++rep.nonManifoldVertices;
      }
    }
  }
  if (rep.nonManifoldVertices > 0 && policy == Mesh::NonManifold::Refuse)
  {
    std::ostringstream s;
    s << rep.nonManifoldVertices << " non-manifold vertex/vertices (faces around a point form more than"
      << " one fan), e.g. point " << rep.exampleVertex;
    rep.ok = false;
    rep.message = s.str();
    return false;
  }
  return true;
}
} // namespace

Mesh::BuildReport Mesh::fromTriangles(
  const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& trisIn, NonManifold nonManifold)
{
  *this = Mesh();
  BuildReport rep;
  const int np = static_cast<int>(points.size());
  for (const auto& t : trisIn)
    for (int v : t)
      if (v < 0 || v >= np)
      {
        rep.ok = false;
        rep.message = "a triangle indexes a point that does not exist";
        return rep;
      }
  Triangles tris = trisIn;
  rep.degenerateFaces = dropRepeatedVertexFaces(tris);
  std::vector<int> across;
  if (!findEdgeNeighbours(tris, np, across, nonManifold, rep))
    return rep;
  orientComponents(tris, across, rep);
  std::vector<int> nonManifoldUses;
  const std::vector<uint8_t> cut = findCuts(tris, np, across, nonManifoldUses, rep);
  UnionFind copies(3 * static_cast<int>(tris.size()));
  if (!findVertexCopies(tris, np, across, cut, nonManifoldUses, nonManifold, copies, rep))
    return rep;
  if ((rep.nonManifoldEdges > 0 || rep.nonManifoldVertices > 0) && repeatsATriangle(tris))
  {
    // (two faces on the same three points make sheets that fold onto each other along the cuts:
    // the fuzzer found their splits adding non-manifold edges. The filter drops such triangles.)
    rep.ok = false;
    rep.message = "a non-manifold surface with a triangle twice (the same three points, either "
                  "orientation): drop duplicate triangles first";
    return rep;
  }
  const std::vector<int> cornerVertex = buildVertices(points, tris, copies, cut);
  if (!buildHalfedges(tris, cornerVertex, rep))
    return rep;
  linkBoundaries();
  return rep;
}

// 5. New vertex ids: one per (input vertex, copy), ordered by input id then copy root. Returns the
//    vertex of each corner (3 f + k).
template <class Copies>
std::vector<int> Mesh::buildVertices(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& tris, Copies& copies, const std::vector<uint8_t>& cut)
{
  const int nf = static_cast<int>(tris.size()), np = static_cast<int>(points.size());
  std::vector<std::pair<int, int>> vc;
  vc.reserve(3 * nf);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      vc.emplace_back(tris[f][k], copies.find(3 * f + k));
  sortByLeadingKey(vc, np, [](const std::pair<int, int>& x) { return x.first; });
  vc.erase(std::unique(vc.begin(), vc.end()), vc.end());
  std::vector<int> cornerVertex(3 * nf);
  {
    // map root -> new id via binary search in vc
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k)
      {
        std::pair<int, int> key(tris[f][k], copies.find(3 * f + k));
        cornerVertex[3 * f + k] =
          static_cast<int>(std::lower_bound(vc.begin(), vc.end(), key) - vc.begin());
      }
  }
  // (the arrays at their final sizes at once, here and at the edges below: grown by doubling, they
  // were copied and touched about twice their memory)
  for (auto* a : { &VOut, &VOrig, &VCopy })
    a->reserve(vc.size());
  VPos.reserve(vc.size());
  VDeleted.reserve(vc.size());
  VLocked.reserve(vc.size());
  FHalfedge.reserve(nf);
  FVersion.reserve(nf);
  FDeleted.reserve(nf);
  for (const auto& p : vc)
  {
    newVertex(points[p.first], p.first);
  }
  // copies of one input vertex are consecutive in vc: link each run into a ring. Copies are locked
  // (a pinched point's fans have no cut edge that would lock them)
  for (size_t i = 0; i < vc.size();)
  {
    size_t j = i + 1;
    while (j < vc.size() && vc[j].first == vc[i].first)
      ++j;
    for (size_t k = i; k < j; ++k)
    {
      VCopy[k] = static_cast<int>(k + 1 < j ? k + 1 : i);
      if (j - i > 1)
        VLocked[k] = 1;
    }
    i = j;
  }
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (cut[3 * f + k])
      {
        VLocked[cornerVertex[3 * f + k]] = 1;
        VLocked[cornerVertex[3 * f + (k + 1) % 3]] = 1;
      }
  return cornerVertex;
}

// 6. Halfedges. Edge ids in order of first use; each directed edge may appear once. False (the
//    mesh left empty) where a directed edge would be used twice.
bool Mesh::buildHalfedges(
  const std::vector<std::array<int, 3>>& tris, const std::vector<int>& cornerVertex, BuildReport& rep)
{
  const int nf = static_cast<int>(tris.size());
  std::vector<std::array<int, 3>> key3; // (min, max, edge id)
  {
    std::vector<std::array<int, 3>> und;
    und.reserve(3 * nf);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k)
      {
        int a = cornerVertex[3 * f + k], b = cornerVertex[3 * f + (k + 1) % 3];
        und.push_back({ std::min(a, b), std::max(a, b), 3 * f + k });
      }
    sortByLeadingKey(und, vertexCapacity(), [](const std::array<int, 3>& x) { return x[0]; });
    size_t ne = 0;
    for (size_t i = 0; i < und.size(); ++i)
      ne += i == 0 || und[i][0] != und[i - 1][0] || und[i][1] != und[i - 1][1] ? 1 : 0;
    for (auto* a : { &HTo, &HNext, &HPrev, &HFace })
      a->reserve(2 * ne);
    EDeleted.reserve(ne);
    std::vector<int> cornerHalfedge(3 * nf, Invalid);
    for (size_t i = 0; i < und.size();)
    {
      size_t j = i;
      while (j < und.size() && und[j][0] == und[i][0] && und[j][1] == und[i][1])
        ++j;
      int h = newEdge(und[i][0], und[i][1]); // h: min -> max
      for (size_t u = i; u < j; ++u)
      {
        int c = und[u][2];
        int a = cornerVertex[c];
        int hh = (a == und[i][0]) ? h : (h ^ 1);
        if (HFace[hh] != Invalid || cornerHalfedge[c] != Invalid)
        {
          *this = Mesh();
          rep.ok = false;
          rep.message = "faces could not be oriented consistently (an edge is used twice in the same"
                        " direction after orientation); the surface is not a valid 2-manifold";
          return false;
        }
        cornerHalfedge[c] = hh;
        HFace[hh] = c / 3; // placeholder face id, fixed below
      }
      i = j;
    }
    for (int f = 0; f < nf; ++f)
    {
      int fid = newFace();
      int h0 = cornerHalfedge[3 * f], h1 = cornerHalfedge[3 * f + 1], h2 = cornerHalfedge[3 * f + 2];
      link(h0, h1);
      link(h1, h2);
      link(h2, h0);
      HFace[h0] = HFace[h1] = HFace[h2] = fid;
      FHalfedge[fid] = h0;
    }
  }
  return true;
}

// Boundary halfedges: each is linked to the boundary halfedge leaving its target.
void Mesh::linkBoundaries()
{
  const int nh = halfedgeCapacity();
  std::vector<int> boundaryOut(vertexCapacity(), Invalid);
  for (int h = 0; h < nh; ++h)
  {
    if (HFace[h] == Invalid)
      boundaryOut[from(h)] = h;
    else if (VOut[from(h)] == Invalid)
      VOut[from(h)] = h;
  }
  for (int h = 0; h < nh; ++h)
  {
    if (HFace[h] == Invalid)
      link(h, boundaryOut[to(h)]);
  }
  for (int v = 0; v < vertexCapacity(); ++v)
    if (boundaryOut[v] != Invalid)
      VOut[v] = boundaryOut[v];
}
} // namespace ebr
