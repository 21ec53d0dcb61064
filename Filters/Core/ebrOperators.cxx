// SPDX-License-Identifier: BSD-3-Clause
//
// The local operators as query/act pairs: proposals (which faces go, which triangles come), the
// geometry and quality constraints, collapse, flip, relocation and the fidelity optimisation.
#include "ebrDriver.h"


namespace ebr
{
namespace detail
{
// ================================================================================================
// Geometry helpers
Vec3 Remesher::faceNormal(int f) const
{
  auto v = Remesh.faceVertices(f);
  const Vec3 &a = Remesh.position(v[0]), &b = Remesh.position(v[1]), &c = Remesh.position(v[2]);
  Vec3 n = (b - a).cross(c - a);
  double l = n.norm();
  return l > 0 ? Vec3(n / l) : Vec3(Vec3::Zero());
}

double Remesher::faceMinAngle(int f) const
{
  auto v = Remesh.faceVertices(f);
  return minAngle(Remesh.position(v[0]), Remesh.position(v[1]), Remesh.position(v[2]));
}

double Remesher::ringMinAngle(int v, std::vector<int>& tmp) const
{
  Remesh.vertexFaces(v, tmp);
  double m = 180;
  for (int f : tmp)
    m = std::min(m, faceMinAngle(f));
  return m;
}

double Remesher::oldMinAngle(const Proposal& p) const
{
  double m = 180;
  for (int f : p.OldFaces)
    m = std::min(m, faceMinAngle(f));
  return m;
}

// The crease bound of a feature edge (a, b) standing for the input line `line` (from a's anchor to
// b's): the two-sided Hausdorff distance between the segment and the line is at most the largest
// distance of the line's points to the segment and of a and b to their anchors. (The distance to
// the segment is convex along each piece of the line, so its maximum is at a point of the line;
// and the closest points of the line, a continuous path from near a to near b, sweep the segment
// but for its ends, whose distance to the line's ends is at most that of a and b to them.)
double Remesher::featureLineBound(const Vec3& a, const Vec3& b, const std::vector<Vec3>& line)
{
  if (line.empty())
    return Inf;
  double d = std::max((a - line.front()).norm(), (b - line.back()).norm());
  for (size_t i = 1; i + 1 < line.size(); ++i)
    d = std::max(d, (line[i] - closestOnSegment(line[i], a, b)).norm());
  return d;
}

// A collapse along a feature edge joins two lines: the new edge must stay within the bound of the
// line it stands for (the survivor does not move: it is a feature vertex).
bool Remesher::featureCollapseOk(int h) const
{
  if (!Remesh.isLocked(Remesh.from(h)))
    return true;
  int far;
  std::vector<Vec3> line;
  if (!Remesh.featureChainAfterCollapse(h, far, line))
    return false;
  return featureLineBound(Remesh.position(Remesh.to(h)), Remesh.position(far), line) <=
    (1.0 - CertificationMargin) * Delta;
}

// Geometry constraint: no new face is degenerate or flipped against the faces it replaces.
bool Remesher::checkGeometry(const Proposal& p, double& newMin) const
{
  constexpr double FoldCos = 0.2; // new normals stay within ~78 degrees of the old ones
  newMin = 180;
  for (const auto& t : p.Tris)
  {
    Vec3 a = pos(p, t.V[0]), b = pos(p, t.V[1]), c = pos(p, t.V[2]);
    Vec3 n = (b - a).cross(c - a);
    double l2 = std::max({ (a - b).squaredNorm(), (b - c).squaredNorm(), (c - a).squaredNorm() });
    double nl = n.norm();
    if (!(nl > 1e-12 * l2))
      return false;
    n /= nl;
    for (const auto& r : t.Ref)
      if (r.squaredNorm() > 0 && n.dot(r) < FoldCos)
        return false;
    newMin = std::min(newMin, minAngle(a, b, c));
  }
  return true;
}

// ================================================================================================
// Proposals: which faces go, which triangles come
void Remesher::proposeCollapse(int h, const Vec3& at, Proposal& p, std::vector<int>& tmp) const
{
  p.clear();
  const int v0 = Remesh.from(h), v1 = Remesh.to(h);
  const int fl = Remesh.face(h), fr = Remesh.face(Mesh::twin(h));
  p.Moved = v1;
  p.MovedPos = at;
  Remesh.vertexFaces(v0, tmp);
  p.OldFaces = tmp;
  Remesh.vertexFaces(v1, tmp);
  for (int f : tmp)
    if (f != fl && f != fr)
      p.OldFaces.push_back(f);
  for (int f : p.OldFaces)
  {
    if (f == fl || f == fr)
      continue;
    auto fv = Remesh.faceVertices(f);
    NewTri t;
    t.Id = f;
    for (int k = 0; k < 3; ++k)
      t.V[k] = fv[k] == v0 ? v1 : fv[k];
    t.Ref[0] = faceNormal(f);
    t.Ref[1] = Vec3::Zero();
    p.Tris.push_back(t);
  }
  if (fl != Invalid)
    p.OldFaces.push_back(fl);
  if (fr != Invalid)
    p.OldFaces.push_back(fr);
  // the faces of v1 other than fl, fr were added once from v1's ring; v0's ring contains fl, fr too
  std::sort(p.OldFaces.begin(), p.OldFaces.end());
  p.OldFaces.erase(std::unique(p.OldFaces.begin(), p.OldFaces.end()), p.OldFaces.end());
  // a face around both v0 and v1 other than fl, fr cannot exist in a valid mesh; dedupe Tris anyway
  std::sort(p.Tris.begin(), p.Tris.end(), [](const NewTri& a, const NewTri& b) { return a.Id < b.Id; });
  p.Tris.erase(std::unique(p.Tris.begin(), p.Tris.end(),
                 [](const NewTri& a, const NewTri& b) { return a.Id == b.Id; }),
    p.Tris.end());
}

void Remesher::proposeRelocation(int v, const Vec3& at, Proposal& p, std::vector<int>& tmp) const
{
  p.clear();
  p.Moved = v;
  p.MovedPos = at;
  Remesh.vertexFaces(v, tmp);
  p.OldFaces = tmp;
  for (int f : p.OldFaces)
  {
    auto fv = Remesh.faceVertices(f);
    NewTri t;
    t.Id = f;
    for (int k = 0; k < 3; ++k)
      t.V[k] = fv[k];
    t.Ref[0] = faceNormal(f);
    t.Ref[1] = Vec3::Zero();
    p.Tris.push_back(t);
  }
}

void Remesher::proposeFlip(int e, Proposal& p) const
{
  p.clear();
  const int a0 = 2 * e, b0 = a0 ^ 1;
  const int va = Remesh.from(a0), vb = Remesh.to(a0);
  const int vc = Remesh.to(Remesh.next(a0)), vd = Remesh.to(Remesh.next(b0));
  const int fa = Remesh.face(a0), fb = Remesh.face(b0);
  p.OldFaces = { fa, fb };
  Vec3 na = faceNormal(fa), nb = faceNormal(fb);
  p.Tris.push_back({ fa, { vd, vc, va }, { na, nb } });
  p.Tris.push_back({ fb, { vc, vd, vb }, { na, nb } });
}

// ================================================================================================
// Operators
//
// Edge collapse (trigger: topology, geometry, fidelity, quality). Tries the midpoint and both end
// points, in both directions where topology allows. `alpha` is the popped angle in the angle pass
// (quality: the new patch must beat it); in simplification the guard angle applies instead.
int Remesher::tryCollapse(int h, double alpha, bool simplifying)
{
  Decision& q = OneDecision;
  if (!queryCollapse(h, alpha, simplifying, DecideScratch[0], q, false))
    return Invalid;
  return actCollapse(q, nullptr);
}

// The query of a collapse of h's edge: true, with the collapse decided in q (halfedge, position,
// proposal, certificate), if one of the tried positions passes every constraint. It changes
// nothing but x, q and the lanes' scratch, so several can run at once (decideBatch()). With
// `track`, q.Read, which the caller gives the box of the two rings of the edge's vertices (what
// the proposals' faces, the link condition, the valences and the certificates' rings read: its
// footprint in a batch), grows by every other place of the remesh the query reads.
bool Remesher::queryCollapse(int h, double alpha, bool simplifying, OpScratch& x, Decision& q, bool track)
{
  if (track)
  {
    // the faces whose queue entries protect the edge's vertices (the coarsening's quality rule)
    for (int v : { Remesh.from(h), Remesh.to(h) })
      if (v < static_cast<int>(SplitCause.size()) && SplitCause[v] != Invalid && !Remesh.isDeletedFace(SplitCause[v]))
        addFace(q.Read, SplitCause[v]);
  }
  const int va = Remesh.from(h), vb = Remesh.to(h);
  struct Try
  {
    int H;
    Vec3 P;
  };
  Try tries[6];
  bool free[6]; // the survivor may move off the tried position (not locked, not a boundary pin)
  int n = 0;
  const bool ba = Remesh.isBoundaryVertex(va), bb = Remesh.isBoundaryVertex(vb);
  const Vec3 pa = Remesh.position(va), pb = Remesh.position(vb), mid = 0.5 * (pa + pb);
  for (int dir = 0; dir < 2; ++dir)
  {
    const int hh = dir == 0 ? h : Mesh::twin(h);
    const int rm = Remesh.from(hh), keep = Remesh.to(hh);
    if (!Remesh.isCollapseOk(hh) || !featureCollapseOk(hh))
      continue;
    const Vec3 pk = Remesh.position(keep), pr = Remesh.position(rm);
    const bool brm = rm == va ? ba : bb, bkeep = keep == va ? ba : bb;
    // both directions lead to the same mesh for the same position: try each position once
    auto add = [&](const Vec3& at, bool movable) {
      for (int i = 0; i < n; ++i)
        if (tries[i].P == at)
          return;
      free[n] = movable;
      tries[n++] = { hh, at };
    };
    if (Remesh.isLocked(keep) || (bkeep && !brm))
      add(pk, false);
    else if (brm && !bkeep)
      add(pr, false);
    else
    {
      add(mid, true);
      add(pk, true);
      add(pr, true);
    }
  }
  Proposal& p = q.P;
  Certificate& c = q.Cert; // (kept between calls: its vectors keep their storage)
  // quality constraint of a collapse proposal
  double oldMin = -1; // (computed when first needed)
  auto qualityOk = [&](const Proposal& prop, int hh) {
    double newMin;
    if (!checkGeometry(prop, newMin))
      return false;
    if (simplifying)
    {
      // newMin >= min(guard, old min angle); every try of this edge replaces the same faces
      if (newMin >= Opt.simplificationAngleGuard)
        return true;
      if (!(oldMin >= 0))
        oldMin = oldMinAngle(prop);
      return newMin >= oldMin;
    }
    double need = alpha;
    const int a = Remesh.from(hh), b = Remesh.to(hh);
    if (protectedBySplit(a) || protectedBySplit(b))
      return false;
    if (a < static_cast<int>(SplitFloor.size()))
      need = std::max(need, SplitFloor[a]);
    if (b < static_cast<int>(SplitFloor.size()))
      need = std::max(need, SplitFloor[b]);
    return newMin > need + 1e-3;
  };
  for (int i = 0; i < n; ++i)
  {
    const int hh = tries[i].H;
    proposeCollapse(hh, tries[i].P, p, x.TmpFaces);
    if (track)
      q.Read.add(tries[i].P);
    if (!qualityOk(p, hh))
      continue;
    // After a collapse the surviving vertex is optimised for fidelity (least squares); the optimised
    // position is proposed first, so a success costs one certificate, not two.
    Vec3 at = tries[i].P;
    bool ok = false;
    if (free[i])
    {
      const Vec3 opt = fidelityTarget(p);
      if ((opt - at).norm() >= 1e-3 * Delta)
      {
        Proposal po;
        proposeCollapse(hh, opt, po, x.TmpFaces);
        if (track)
          q.Read.add(opt);
        if (qualityOk(po, hh) && certify(po, c, x, track ? &q.Read : nullptr))
        {
          p = po;
          at = opt;
          ok = true;
        }
      }
    }
    if (!ok && !certify(p, c, x, track ? &q.Read : nullptr))
      continue;
    q.H = hh;
    q.At = at;
    return true;
  }
  return false;
}

// The act of a decided collapse: makes it, commits its certificate, returns the survivor. With
// `wrote`, that box grows by every place of the remesh the collapse changes.
int Remesher::actCollapse(Decision& q, Box* wrote)
{
  const int keep = Remesh.to(q.H);
  recordChange(wrote, q.P, q.Cert); // (before the collapse: the old faces' corners)
  Remesh.collapse(q.H);
  Remesh.setPosition(keep, q.At);
  commit(q.P, q.Cert);
  return keep;
}

bool Remesher::tryFlip(int e, double margin)
{
  Decision& q = OneDecision;
  if (!queryFlip(e, margin, DecideScratch[0], q, false))
    return false;
  actFlip(q, nullptr);
  return true;
}

// The query of a flip of edge e: true, with the flip decided in q, if it raises the smallest angle
// of its two faces by more than `margin` and passes every constraint. Like queryCollapse(), it
// changes nothing but x, q and the lanes' scratch; with `track`, q.Read grows by what it read
// beyond the two faces' corners and the far corners' rings (isFlipOk()), which the caller's box
// holds.
bool Remesher::queryFlip(int e, double margin, OpScratch& x, Decision& q, bool track)
{
  if (!Opt.allowFlips || !Remesh.isFlipOk(e))
    return false;
  // (seam edges are boundary edges of the cut mesh: isFlipOk refuses them)
  proposeFlip(e, q.P);
  double newMin;
  if (!checkGeometry(q.P, newMin))
    return false;
  if (!(newMin > oldMinAngle(q.P) + margin))
    return false;
  if (!certify(q.P, q.Cert, x, track ? &q.Read : nullptr))
    return false;
  q.E = e;
  return true;
}

void Remesher::actFlip(Decision& q, Box* wrote)
{
  recordChange(wrote, q.P, q.Cert);
  Remesh.flip(q.E);
  commit(q.P, q.Cert);
  ++Statistics.flips;
}

bool Remesher::tryRelocate(int v, const Vec3& target, double requiredMin)
{
  if (Remesh.isLocked(v) || Remesh.isIsolated(v))
    return false;
  Decision& q = OneDecision;
  if (!queryRelocationTo(v, target, requiredMin, DecideScratch[0], q, false))
    return false;
  actRelocation(q, nullptr);
  return true;
}

// The query of a relocation of v to `target` (geometry, quality >= requiredMin, fidelity): true,
// with the relocation decided in q. Changes nothing but x, q and the lanes' scratch; with `track`,
// q.Read also gets the target and what the certificate read.
bool Remesher::queryRelocationTo(int v, const Vec3& target, double requiredMin, OpScratch& x, Decision& q, bool track)
{
  if (track)
    q.Read.add(target);
  proposeRelocation(v, target, q.P, x.TmpFaces);
  double newMin;
  if (!checkGeometry(q.P, newMin) || newMin < requiredMin)
    return false;
  if (!certify(q.P, q.Cert, x, track ? &q.Read : nullptr))
    return false;
  q.V = v;
  q.At = target;
  return true;
}

// Relocation for quality: the centroid of the neighbours (boundary: of the two boundary neighbours)
// projected onto the input, then halfway there; must raise the ring's min angle by `margin`.
bool Remesher::relocateForQuality(int v, double margin)
{
  Decision& q = OneDecision;
  if (!queryRelocation(v, margin, DecideScratch[0], q, false))
    return false;
  actRelocation(q, nullptr);
  return true;
}

// The query of relocateForQuality(): true, with the relocation decided in q, if a target passes
// every constraint. Like queryCollapse(), it changes nothing but x, q and the lanes' scratch; with
// `track`, q.Read, which the caller gives the box of v's two rings, grows by every other place of
// the remesh it reads.
bool Remesher::queryRelocation(int v, double margin, OpScratch& x, Decision& q, bool track)
{
  if (Remesh.isLocked(v) || Remesh.isIsolated(v))
    return false;
  Remesh.outgoing(v, x.Ring);
  Vec3 c = Vec3::Zero();
  int n = 0;
  if (Remesh.isBoundaryVertex(v))
  {
    const int h = Remesh.halfedge(v);
    c = Remesh.position(Remesh.to(h)) + Remesh.position(Remesh.from(Remesh.prev(h)));
    n = 2;
  }
  else
  {
    for (int h : x.Ring)
    {
      c += Remesh.position(Remesh.to(h));
      ++n;
    }
  }
  x.Ring.clear();
  if (n == 0)
    return false;
  c /= n;
  const double oldMin = ringMinAngle(v, x.TmpFaces);
  const Vec3 pv = Remesh.position(v);
  const Vec3 target = projectToInput(c, Certs.vertex(v).F);
  for (double w : { 1.0, 0.5 })
    if (queryRelocationTo(v, pv + w * (target - pv), oldMin + margin, x, q, track))
      return true;
  return false;
}

void Remesher::actRelocation(Decision& q, Box* wrote)
{
  recordChange(wrote, q.P, q.Cert); // (before the move: the vertex's old place)
  Remesh.setPosition(q.V, q.At);
  for (int f : q.P.OldFaces)
    Remesh.touchFace(f);
  commit(q.P, q.Cert);
}

// Fidelity optimisation of one vertex (authors' least squares): sample pairs on its faces give
// linear equations in the vertex through its barycentric weight; a Gauss-Newton step, blended 0.9,
// twice. Applied only if all constraints hold; quality: no angle below min(floorAngle, current).
Vec3 Remesher::fidelityTarget(const Proposal& p) const
{
  const int v = p.Moved;
  Vec3 x = p.MovedPos;
  const int hint = Certs.vertex(v).F;
  // The input face each sample's projection landed on: the second iteration's samples are near the
  // first's, so their descents start there. In the first, a sample on a triangle also starts from
  // the triangle's other corners' faces (the moved vertex may have come from far: a collapse).
  constexpr int MaxHints = 64;
  int hints[MaxHints];
  for (int it = 0; it < 2; ++it)
  {
    Vec3 num = Vec3::Zero();
    double den = 0;
    int k = 0; // (the sample's index)
    auto sample = [&](const Vec3& s, double w, int h2, int h3) {
      int found = Invalid;
      const bool again = it > 0 && k < MaxHints && hints[k] != Invalid;
      Vec3 y = again ? projectToInput(s, hints[k], Invalid, Invalid, &found)
                     : projectToInput(s, hint, h2, h3, &found);
      if (it == 0 && k < MaxHints)
        hints[k] = found;
      ++k;
      num += w * (y - s);
      den += w * w;
    };
    sample(x, 1.0, Invalid, Invalid);
    for (const auto& t : p.Tris)
    {
      Vec3 o = Vec3::Zero();
      int own = 0, other[2] = { Invalid, Invalid }, no = 0;
      for (int j = 0; j < 3; ++j)
        if (t.V[j] != v)
        {
          o += pos(p, t.V[j]);
          if (no < 2)
            other[no++] = Certs.vertex(t.V[j]).F;
        }
        else
          ++own;
      if (own != 1)
        continue;
      sample((x + o) / 3.0, 1.0 / 3.0, other[0], other[1]);
      sample((4.0 * x + o) / 6.0, 2.0 / 3.0, other[0], other[1]);
    }
    if (den <= 0)
      return p.MovedPos;
    x += 0.9 * num / den;
  }
  return x;
}

bool Remesher::optimizeVertex(int v, double floorAngle)
{
  if (Remesh.isLocked(v) || Remesh.isIsolated(v))
    return false;
  Proposal p;
  proposeRelocation(v, Remesh.position(v), p);
  const double oldMin = oldMinAngle(p);
  const Vec3 x = fidelityTarget(p);
  if ((x - Remesh.position(v)).norm() < 1e-3 * Delta)
    return false;
  return tryRelocate(v, x, std::min(floorAngle, oldMin));
}

// Longest-side propagation path (Rivara): walk from the face's longest edge to the neighbour's longest
// edge until both faces agree (a terminal edge) or the boundary is reached; then flip the terminal

void Remesher::flipAround(int v)
{
  if (!Opt.allowFlips)
    return;
  Remesh.outgoing(v, TmpOut);
  std::vector<int> opp;
  for (int h : TmpOut)
    if (!Remesh.isBoundaryHalfedge(h))
      opp.push_back(Mesh::edge(Remesh.next(h)));
  for (int e : opp)
    if (!Remesh.isDeletedEdge(e) && tryFlip(e, 1e-3))
      ;
}
} // namespace detail
} // namespace ebr
