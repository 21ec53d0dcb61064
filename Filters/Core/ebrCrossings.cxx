// SPDX-License-Identifier: BSD-3-Clause
//
// The no-crossing constraint: no new triangle crosses, touches or overlaps another face of the remesh.
#include "ebrDriver.h"


namespace ebr
{
namespace detail
{
bool Remesher::crossedBefore(const Proposal& p, int g, double eps, double tol, bool proper) const
{
  for (int f : p.OldFaces)
    if (facesMet(f, g, eps, tol, proper))
      return true;
  return false;
}

// Geometry constraint, global part: no new triangle may cross a face of the rest of the remesh
// (faces sharing an edge with it are left to the fold-over test), unless a face it replaces crossed
// that face already.
bool Remesher::crossesOtherFaces(const Proposal& p, CrossScratch& x)
{
  // (its own stamps, x: it runs as a task of certify(), beside others)
  if (static_cast<int>(x.Stamp.size()) < Remesh.faceCapacity())
    x.Stamp.resize(Remesh.faceCapacity(), 0);
  const int own = ++x.StampNow;
  for (int f : p.OldFaces)
    x.Stamp[f] = own;
  auto meet = [](const Vec3& lo1, const Vec3& hi1, const Vec3& lo2, const Vec3& hi2) {
    return !((lo1.array() > hi2.array()).any() || (hi1.array() < lo2.array()).any());
  };
  const int nt = static_cast<int>(p.Tris.size());
  x.Tri.resize(nt);
  for (int i = 0; i < nt; ++i)
  {
    const auto& t = p.Tris[i];
    auto& G = x.Tri[i];
    for (int k = 0; k < 3; ++k)
      G.P[k] = pos(p, t.V[k]);
    const Vec3* tp = G.P;
    const double scale = std::max({ (tp[1] - tp[0]).squaredNorm(), (tp[2] - tp[1]).squaredNorm(),
      (tp[0] - tp[2]).squaredNorm() });
    G.Eps = 1e-12 * scale * std::sqrt(scale);
    G.Tol = contactTolerance(tp);
    const Vec3 grow = Vec3::Constant(G.Tol);
    G.Lo = tp[0].cwiseMin(tp[1]).cwiseMin(tp[2]) - grow;
    G.Hi = tp[0].cwiseMax(tp[1]).cwiseMax(tp[2]) + grow;
    const int k = t.V[0] == p.Moved ? 0 : t.V[1] == p.Moved ? 1 : t.V[2] == p.Moved ? 2 : -1;
    G.RimLo = k < 0 ? G.Lo : Vec3(tp[(k + 1) % 3].cwiseMin(tp[(k + 2) % 3]) - grow);
    G.RimHi = k < 0 ? G.Hi : Vec3(tp[(k + 1) % 3].cwiseMax(tp[(k + 2) % 3]) + grow);
  }
  for (int i = 0; i < nt; ++i)
  {
    const auto& t = p.Tris[i];
    const auto& G = x.Tri[i];
    Grid.cellsOfBox(G.Lo, G.Hi, x.Keys); // (the box grown by the contact tolerance)
    ++x.TestStampNow;
    if (static_cast<int>(x.TestStamp.size()) < Remesh.faceCapacity())
      x.TestStamp.resize(Remesh.faceCapacity(), 0);
    for (uint64_t k : x.Keys)
    {
      const std::vector<int>* cell = Grid.cell(k);
      if (!cell)
        continue;
      for (int g : *cell)
      {
        if (x.Stamp[g] == own || x.TestStamp[g] == x.TestStampNow || Remesh.isDeletedFace(g))
          continue;
        x.TestStamp[g] = x.TestStampNow; // a face in several cells is tested once
        auto gv = Remesh.faceVertices(g);
        const Vec3 up[3] = { Remesh.position(gv[0]), Remesh.position(gv[1]), Remesh.position(gv[2]) };
        if (!meet(up[0].cwiseMin(up[1]).cwiseMin(up[2]), up[0].cwiseMax(up[1]).cwiseMax(up[2]), G.Lo, G.Hi))
          continue; // boxes apart
        const int shared = sharedCorners(gv, t.V);
        if (shared >= 2)
          continue;
        if (trianglesMeet(G.P, up, G.Eps, G.Tol, shared) &&
          !crossedBefore(p, g, G.Eps, G.Tol, trianglesCross(G.P, up, G.Eps)))
          return true;
      }
    }
  }
  // The new triangles among themselves: the faces of one vertex's star that share no edge can
  // cross when the star is folded (a relocation in a valence-4 star of a curved patch did it, found
  // by the fuzzer: each new normal stayed within checkGeometry()'s limit of its own old one). The
  // grid loop above skips them, as they replace faces of the patch. Two faces of a star share its
  // centre, the moved vertex: an edge from there starts on the other face's plane and cannot cross
  // it properly, so only the edge opposite the centre (its "rim" edge) is tested against the other
  // face, and only where their boxes meet (around a vertex of valence 2048 nearly all pairs are
  // pruned by that; the triangles' own boxes all hold the centre).
  for (int i = 0; i < nt; ++i)
  {
    const auto& t = p.Tris[i];
    const auto& G = x.Tri[i];
    for (int j = i + 1; j < nt; ++j)
    {
      const auto& H = x.Tri[j];
      const bool ij = meet(G.RimLo, G.RimHi, H.Lo, H.Hi), ji = meet(H.RimLo, H.RimHi, G.Lo, G.Hi);
      if (!ij && !ji)
        continue;
      const auto& u = p.Tris[j];
      const int shared = sharedCorners(t.V, u.V);
      if (shared >= 2)
        continue; // neighbours across an edge: the fold-over test's
      // (with the centre shared, trianglesMeet() tests the rims, what ij and ji pruned for)
      const double tol = std::max(G.Tol, H.Tol);
      if (trianglesMeet(G.P, H.P, G.Eps, tol, shared) &&
        !oldPairCrossed(p, i, j, G.Eps, tol, trianglesCross(G.P, H.P, G.Eps)))
        return true;
    }
  }
  return false;
}

// True if the faces that new triangles i and j replace (the same ids: a collapse or a relocation
// keeps each surviving face's id) crossed each other already (`proper`), or met: the intersection
// is then the input's own (an input that intersects itself within one star), as crossedBefore()
// allows for other faces.
bool Remesher::oldPairCrossed(const Proposal& p, int i, int j, double eps, double tol, bool proper) const
{
  const int fi = p.Tris[i].Id, fj = p.Tris[j].Id;
  auto replaced = [&](int f) {
    return f >= 0 && f < Remesh.faceCapacity() && !Remesh.isDeletedFace(f) &&
      std::find(p.OldFaces.begin(), p.OldFaces.end(), f) != p.OldFaces.end();
  };
  return replaced(fi) && replaced(fj) && facesMet(fi, fj, eps, tol, proper);
}

} // namespace detail
} // namespace ebr
