// SPDX-License-Identifier: BSD-3-Clause
//
// The longest-side-propagation split (Rivara).
#include "ebrDriver.h"


namespace ebr
{
namespace detail
{
bool Remesher::splitLongestSide(int f, double alpha)
{
  auto longest = [&](int face) {
    auto hs = Remesh.faceHalfedges(face);
    int best = hs[0];
    double bl = -1;
    for (int h : hs)
    {
      double l = (Remesh.position(Remesh.to(h)) - Remesh.position(Remesh.from(h))).squaredNorm();
      if (l > bl || (l == bl && h < best))
      {
        bl = l;
        best = h;
      }
    }
    return best;
  };
  int h = longest(f);
  for (int step = 0; step < 64; ++step)
  {
    const int o = Mesh::twin(h);
    if (Remesh.isBoundaryHalfedge(o))
      break;
    const int g = Remesh.face(o);
    const int hg = longest(g);
    if (Mesh::edge(hg) == Mesh::edge(h))
      break;
    h = hg;
  }
  const int e = Mesh::edge(h);
  if (Remesh.isBoundaryEdge(e) && Remesh.isLocked(Remesh.from(h)) && Remesh.isLocked(Remesh.to(h)) &&
    !Remesh.isFeatureEdge(e))
    return false; // a seam edge: its copy on the other side would not follow
  // (a feature edge splits at its midpoint, which stays on the feature line: Mesh::split())
  if (Remesh.isGluedEdge(e))
    return false; // a non-manifold edge: its other sheets would not follow
  if (Remesh.numVertices() >= MaxV)
  {
    Statistics.hitVertexCap = true;
    return false;
  }
  if (Remesh.numVertices() >= RoundMaxV)
    return false; // the escalation round's budget (run())
  // Refinement depth: a split vertex is one generation younger than the edge it splits. Bisection
  // alone does not raise angles, so past a few generations more splits only feed a runaway
  // refinement (seen at 40 degrees); the depth bound makes splits finite wherever they happen.
  Generation.resize(Remesh.vertexCapacity(), 0);
  const int gen = 1 + std::max(Generation[Remesh.from(h)], Generation[Remesh.to(h)]);
  if (gen > MaxGeneration)
  {
    Statistics.hitRefinementDepth = true;
    return false;
  }
  if (tryFlip(e, 1e-3))
    return true;
  // A split at the midpoint leaves the surface as it is: each new face is a part of an old one, so
  // its distance to the input is at most the old face's certified bound, and the two halves of an old
  // face together are that face, so every input certificate that named it stays true when it names
  // both halves. No certificate needs computing (the paper: the split's trigger is always true);
  // moving the new vertex afterwards is an ordinary, certified relocation.
  const int a = Remesh.from(h), b = Remesh.to(h);
  const Vec3 mid = 0.5 * (Remesh.position(a) + Remesh.position(b));
  {
    // That holds for the midpoint as computed only where its rounding is negligible: far from the
    // origin (coordinates 2^48 times the surface's size, found by the fuzzer) the rounded midpoint
    // moved the surface by a good part of delta and made crossings. The sum's rounding error, exact
    // by TwoSum, bounds how far the computed midpoint is from the true one.
    double dev = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double x = Remesh.position(a)[k], y = Remesh.position(b)[k], sum = x + y, yy = sum - x;
      dev = std::max(dev, 0.5 * std::abs((x - (sum - yy)) + (y - yy)));
    }
    if (dev > 1e-6 * Delta)
    {
      Statistics.hitPrecisionLimit = true;
      return false;
    }
  }
  if (Remesh.isFeatureEdge(e))
  {
    // the halves of a feature edge stand for the two parts of its line: both within the bound
    std::vector<Vec3> toMid, fromMid;
    Remesh.featureSplitLines(e, mid, toMid, fromMid);
    const double limit = (1.0 - CertificationMargin) * Delta;
    const int fa = Remesh.to(2 * e + 1), fb = Remesh.to(2 * e);
    if (featureLineBound(Remesh.position(fa), mid, toMid) > limit ||
      featureLineBound(mid, Remesh.position(fb), fromMid) > limit)
      return false;
  }
  const int fh = Remesh.face(2 * e), fo = Remesh.face(2 * e + 1);
  // Two faces with the same apex (a closed two-face "pillow"): the split would join v to the apex twice.
  if (fh != Invalid && fo != Invalid && Remesh.to(Remesh.next(2 * e)) == Remesh.to(Remesh.next(2 * e + 1)))
    return false;
  Contacts added; // (an input without contacts has a remesh without: halves of faces without any have none)
  if (InputContacts.Meets > 0 && splitAddsContacts(e, mid, added))
    return false;
  if (Recording)
  {
    // what the split changes: the two faces (their corners' rings), the input faces that name them
    // as witnesses (which get the halves too) and those witnesses
    for (int parent : { fh, fo })
      if (parent != Invalid)
      {
        addFace(*Recording, parent);
        for (int t : Certs.witnessOf(parent))
        {
          addInputFace(*Recording, t);
          for (int w : Certs.witnesses(t))
            addFace(*Recording, w);
        }
      }
  }
  const InputDistance vi = queryNear(mid, Certs.vertex(a).F, Certs.vertex(b).F);
  const int v = Remesh.split(e, mid);
  RemeshContacts.Meets += added.Meets;
  RemeshContacts.Crossings += added.Crossings;
  SplitFloor.resize(Remesh.vertexCapacity(), -1.0);
  SplitFloor[v] = alpha;
  SplitCause.resize(Remesh.vertexCapacity(), Invalid);
  Generation.resize(Remesh.vertexCapacity(), 0);
  Generation[v] = gen;
  {
    CertificateStore::Split s;
    s.NewVertex = v;
    s.NewVertexDistance = vi;
    const auto& added = Remesh.lastNewFaces(); // the half of fh (if any) first, then the half of fo
    size_t k = 0;
    for (int side = 0; side < 2; ++side)
    {
      const int parent = side == 0 ? fh : fo;
      if (parent == Invalid)
        continue;
      s.Parents[side] = parent;
      s.Halves[side] = added[k++];
      Grid.remove(parent);
      Grid.insert(Remesh, parent);
      Grid.insert(Remesh, s.Halves[side]);
    }
    Certs.commitSplit(Remesh, s);
    ++Ops;
    if (ValidateEveryOperator)
      validateAfter("a split");
  }
  ++Statistics.splits;
  Remesh.vertexFaces(v, TmpFaces);
  for (int g : TmpFaces)
    for (int u : Remesh.faceVertices(g))
      markChanged(u);
  optimizeVertex(v, Theta);
  flipAround(v);
  if (!Remesh.isDeletedFace(f))
    SplitCause[v] = f;
  return true;
}

// The halves of a face lie in it, so a split makes no contact where its faces had none; but the
// halves of a face that crosses another may both cross it, and the crossing pairs multiply around
// the input's own. The split is refused where the halves' contacts (or crossings) exceed the faces'
// by more than the room the remesh has below the input's count (RemeshContacts, InputContacts):
// the remesh never has more than the input. `added`: how many the split adds. The test is every
// operator's (crossesOtherFaces()), on a proposal whose moved vertex is the one the split would
// make (id -2, at mid). Splits are made one at a time, in the queue's order, so the room each
// one sees does not depend on the threads (nor do the recounts: exact counts).
bool Remesher::splitAddsContacts(int e, const Vec3& mid, Contacts& added)
{
  Proposal& p = SplitProposal;
  p.clear();
  p.Moved = -2;
  p.MovedPos = mid;
  const int h = 2 * e;
  for (int side : { h, h ^ 1 })
  {
    const int f = Remesh.face(side);
    if (f == Invalid)
      continue;
    p.OldFaces.push_back(f);
    const int apex = Remesh.to(Remesh.next(side));
    const int from = Remesh.from(side), to = Remesh.to(side);
    p.Tris.push_back({ f, { from, -2, apex }, {} });
    p.Tris.push_back({ f, { -2, to, apex }, {} });
  }
  auto room = [&]() {
    return Contacts{ std::max(0, InputContacts.Meets - RemeshContacts.Meets),
      std::max(0, InputContacts.Crossings - RemeshContacts.Crossings) };
  };
  if (!crossesOtherFaces(p, DecideScratch[0].Cross, room(), &added))
    return false;
  // The bound only rises (the operators that remove contacts do not count them): where it has
  // risen since the last count, count again, exactly, and try once more. At most
  // MaxContactRecounts times a run: each count is a pass over the remesh.
  if (RemeshContacts.Meets == CountedContacts.Meets && RemeshContacts.Crossings == CountedContacts.Crossings)
    return true;
  if (ContactRecounts >= MaxContactRecounts)
    return true;
  ++ContactRecounts;
  RemeshContacts = CountedContacts = countContacts();
  return crossesOtherFaces(p, DecideScratch[0].Cross, room(), &added);
}

} // namespace detail
} // namespace ebr
