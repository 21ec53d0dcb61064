// SPDX-License-Identifier: BSD-3-Clause
//
// The no-crossing constraint: no new triangle crosses, touches or overlaps another face of the remesh.
#include "ebrDriver.h"


namespace ebr
{
namespace detail
{
namespace
{
bool boxesMeet(const Vec3& lo1, const Vec3& hi1, const Vec3& lo2, const Vec3& hi2)
{
  return !((lo1.array() > hi2.array()).any() || (hi1.array() < lo2.array()).any());
}
} // namespace

// The corners of a triangle, its box and the box of its edge opposite corner `moved` (-1: none),
// both grown by the contact tolerance, and the margins of its tests.
void Remesher::CrossScratch::Geometry::set(const Vec3 (&tp)[3], int moved)
{
  for (int k = 0; k < 3; ++k)
    P[k] = tp[k];
  const double scale = std::max(
    { (tp[1] - tp[0]).squaredNorm(), (tp[2] - tp[1]).squaredNorm(), (tp[0] - tp[2]).squaredNorm() });
  Eps = 1e-12 * scale * std::sqrt(scale);
  Tol = contactTolerance(tp);
  const Vec3 grow = Vec3::Constant(Tol);
  Lo = tp[0].cwiseMin(tp[1]).cwiseMin(tp[2]) - grow;
  Hi = tp[0].cwiseMax(tp[1]).cwiseMax(tp[2]) + grow;
  RimLo = moved < 0 ? Lo : Vec3(tp[(moved + 1) % 3].cwiseMin(tp[(moved + 2) % 3]) - grow);
  RimHi = moved < 0 ? Hi : Vec3(tp[(moved + 1) % 3].cwiseMax(tp[(moved + 2) % 3]) + grow);
}

// The contacts of the faces p replaces: with the rest of the remesh (faces not stamped `own` in
// x.Stamp), and among themselves, each pair once; faces sharing an edge are left out, as for the
// new triangles. Its own stamps and keys: crossesOtherFaces() calls it in the middle of its loop.
Contacts Remesher::contactsOfReplacedFaces(const Proposal& p, CrossScratch& x, int own) const
{
  Contacts c;
  const int no = static_cast<int>(p.OldFaces.size());
  x.Old.resize(no);
  for (int i = 0; i < no; ++i)
  {
    const auto fv = Remesh.faceVertices(p.OldFaces[i]);
    const Vec3 tp[3] = { Remesh.position(fv[0]), Remesh.position(fv[1]), Remesh.position(fv[2]) };
    x.Old[i].set(tp, -1);
  }
  if (static_cast<int>(x.OldTestStamp.size()) < Remesh.faceCapacity())
    x.OldTestStamp.resize(Remesh.faceCapacity(), 0);
  for (int i = 0; i < no; ++i)
  {
    const int f = p.OldFaces[i];
    const auto fv = Remesh.faceVertices(f);
    const auto& G = x.Old[i];
    Grid.cellsOfBox(G.Lo, G.Hi, x.OldKeys);
    ++x.OldTestStampNow;
    for (uint64_t k : x.OldKeys)
    {
      const std::vector<int>* cell = Grid.cell(k);
      if (!cell)
        continue;
      for (int g : *cell)
      {
        if (x.Stamp[g] == own || x.OldTestStamp[g] == x.OldTestStampNow || Remesh.isDeletedFace(g))
          continue;
        x.OldTestStamp[g] = x.OldTestStampNow;
        const auto gv = Remesh.faceVertices(g);
        const Vec3 up[3] = { Remesh.position(gv[0]), Remesh.position(gv[1]), Remesh.position(gv[2]) };
        if (!boxesMeet(up[0].cwiseMin(up[1]).cwiseMin(up[2]), up[0].cwiseMax(up[1]).cwiseMax(up[2]), G.Lo, G.Hi))
          continue;
        const int shared = sharedCorners(gv, fv);
        if (shared < 2 && trianglesMeet(G.P, up, G.Eps, G.Tol, shared))
        {
          ++c.Meets;
          c.Crossings += trianglesCross(G.P, up, G.Eps) ? 1 : 0;
        }
      }
    }
  }
  for (int i = 0; i < no; ++i)
    for (int j = i + 1; j < no; ++j)
    {
      const auto &G = x.Old[i], &H = x.Old[j];
      if (!boxesMeet(G.Lo, G.Hi, H.Lo, H.Hi))
        continue;
      const int shared = sharedCorners(Remesh.faceVertices(p.OldFaces[i]), Remesh.faceVertices(p.OldFaces[j]));
      if (shared < 2 && trianglesMeet(G.P, H.P, G.Eps, std::max(G.Tol, H.Tol), shared))
      {
        ++c.Meets;
        c.Crossings += trianglesCross(G.P, H.P, G.Eps) ? 1 : 0;
      }
    }
  return c;
}

// Geometry constraint, global part: the new triangles may not meet (cross, touch, overlap or come
// closer than the contact tolerance) faces of the rest of the remesh or each other, beyond what the
// faces they replace did: no more contacts, and no more proper crossings, than before. (Faces
// sharing an edge are left to the fold-over test.) An input without contacts so gets a remesh
// without; one with them keeps at most their number: an operator never adds one, so a split of a
// face that crosses another into two that both cross it is refused, where a per-pair exemption let
// crossings multiply around the input's own.
bool Remesher::crossesOtherFaces(const Proposal& p, CrossScratch& x, Contacts extra, Contacts* change)
{
  // (its own stamps, x: it runs as a task of certify(), beside others)
  if (static_cast<int>(x.Stamp.size()) < Remesh.faceCapacity())
    x.Stamp.resize(Remesh.faceCapacity(), 0);
  const int own = ++x.StampNow;
  for (int f : p.OldFaces)
    x.Stamp[f] = own;
  const int nt = static_cast<int>(p.Tris.size());
  x.Tri.resize(nt);
  for (int i = 0; i < nt; ++i)
  {
    const auto& t = p.Tris[i];
    const Vec3 tp[3] = { pos(p, t.V[0]), pos(p, t.V[1]), pos(p, t.V[2]) };
    const int k = t.V[0] == p.Moved ? 0 : t.V[1] == p.Moved ? 1 : t.V[2] == p.Moved ? 2 : -1;
    x.Tri[i].set(tp, k);
  }
  // The contacts the new triangles make, against what the replaced faces had (counted at the
  // first contact: nearly every operator makes none).
  Contacts made, before;
  bool counted = false;
  auto tooMany = [&](bool crossing) {
    ++made.Meets;
    made.Crossings += crossing ? 1 : 0;
    if (!counted)
    {
      before = contactsOfReplacedFaces(p, x, own);
      counted = true;
    }
    return made.Meets > before.Meets + extra.Meets || made.Crossings > before.Crossings + extra.Crossings;
  };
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
        if (!boxesMeet(up[0].cwiseMin(up[1]).cwiseMin(up[2]), up[0].cwiseMax(up[1]).cwiseMax(up[2]), G.Lo, G.Hi))
          continue; // boxes apart
        const int shared = sharedCorners(gv, t.V);
        if (shared >= 2)
          continue;
        if (trianglesMeet(G.P, up, G.Eps, G.Tol, shared) && tooMany(trianglesCross(G.P, up, G.Eps)))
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
      const bool ij = boxesMeet(G.RimLo, G.RimHi, H.Lo, H.Hi), ji = boxesMeet(H.RimLo, H.RimHi, G.Lo, G.Hi);
      if (!ij && !ji)
        continue;
      const auto& u = p.Tris[j];
      const int shared = sharedCorners(t.V, u.V);
      if (shared >= 2)
        continue; // neighbours across an edge: the fold-over test's
      // (with the centre shared, trianglesMeet() tests the rims, what ij and ji pruned for)
      const double tol = std::max(G.Tol, H.Tol);
      if (trianglesMeet(G.P, H.P, G.Eps, tol, shared) && tooMany(trianglesCross(G.P, H.P, G.Eps)))
        return true;
    }
  }
  if (change)
  {
    // (without a contact made, `before` was not counted: the change is at most 0, and 0 keeps an
    // upper bound)
    change->Meets = made.Meets - before.Meets;
    change->Crossings = made.Crossings - before.Crossings;
  }
  return false;
}

Contacts Remesher::countContacts()
{
  constexpr int FacesPerTask = 256;
  const int nf = Remesh.faceCapacity(), nt = (nf + FacesPerTask - 1) / FacesPerTask;
  struct alignas(64) Lane
  {
    std::vector<int> Stamp;
    std::vector<uint64_t> Keys;
    int Now = 0;
  };
  std::vector<Lane> lanes(Lanes->lanes());
  std::vector<Contacts> found(nt);
  Lanes->run(nt, [&](int j, int lane) {
    Lane& l = lanes[lane];
    if (l.Stamp.empty())
      l.Stamp.assign(nf, 0);
    Contacts& c = found[j];
    for (int f = j * FacesPerTask; f < std::min(nf, (j + 1) * FacesPerTask); ++f)
    {
      if (Remesh.isDeletedFace(f))
        continue;
      const auto fv = Remesh.faceVertices(f);
      const Vec3 tp[3] = { Remesh.position(fv[0]), Remesh.position(fv[1]), Remesh.position(fv[2]) };
      CrossScratch::Geometry G;
      G.set(tp, -1);
      Grid.cellsOfBox(G.Lo, G.Hi, l.Keys);
      ++l.Now;
      for (uint64_t k : l.Keys)
      {
        const std::vector<int>* cell = Grid.cell(k);
        if (!cell)
          continue;
        for (int g : *cell)
        {
          if (g <= f || l.Stamp[g] == l.Now || Remesh.isDeletedFace(g))
            continue;
          l.Stamp[g] = l.Now;
          const auto gv = Remesh.faceVertices(g);
          const Vec3 up[3] = { Remesh.position(gv[0]), Remesh.position(gv[1]), Remesh.position(gv[2]) };
          if (!boxesMeet(up[0].cwiseMin(up[1]).cwiseMin(up[2]), up[0].cwiseMax(up[1]).cwiseMax(up[2]), G.Lo, G.Hi))
            continue;
          const int shared = sharedCorners(gv, fv);
          if (shared < 2 && trianglesMeet(G.P, up, G.Eps, G.Tol, shared))
          {
            ++c.Meets;
            c.Crossings += trianglesCross(G.P, up, G.Eps) ? 1 : 0;
          }
        }
      }
    }
    return true;
  });
  Contacts total;
  for (const Contacts& c : found)
  {
    total.Meets += c.Meets;
    total.Crossings += c.Crossings;
  }
  return total;
}

} // namespace detail
} // namespace ebr
