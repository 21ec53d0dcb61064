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
    auto hs = M.faceHalfedges(face);
    int best = hs[0];
    double bl = -1;
    for (int h : hs)
    {
      double l = (M.position(M.to(h)) - M.position(M.from(h))).squaredNorm();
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
    if (M.isBoundaryHalfedge(o))
      break;
    const int g = M.face(o);
    const int hg = longest(g);
    if (Mesh::edge(hg) == Mesh::edge(h))
      break;
    h = hg;
  }
  const int e = Mesh::edge(h);
  if (M.isBoundaryEdge(e) && M.isLocked(M.from(h)) && M.isLocked(M.to(h)))
    return false; // a seam edge: its copy on the other side would not follow
  if (M.numVertices() >= MaxV)
  {
    S.hitVertexCap = true;
    return false;
  }
  if (M.numVertices() >= RoundMaxV)
    return false; // the escalation round's budget (run())
  // Refinement depth: a split vertex is one generation younger than the edge it splits. Bisection
  // alone does not raise angles, so past a few generations more splits only feed a runaway
  // refinement (seen at 40 degrees); the depth bound makes splits finite wherever they happen.
  Generation.resize(M.vertexCapacity(), 0);
  const int gen = 1 + std::max(Generation[M.from(h)], Generation[M.to(h)]);
  if (gen > MaxGeneration)
  {
    S.hitRefinementDepth = true;
    return false;
  }
  if (tryFlip(e, 1e-3))
    return true;
  // A split at the midpoint leaves the surface as it is: each new face is a part of an old one, so
  // its distance to the input is at most the old face's certified bound, and the two halves of an old
  // face together are that face, so every input certificate that named it stays true when it names
  // both halves. No certificate needs computing (the paper: the split's trigger is always true);
  // moving the new vertex afterwards is an ordinary, certified relocation.
  const int a = M.from(h), b = M.to(h);
  const Vec3 mid = 0.5 * (M.position(a) + M.position(b));
  {
    // That holds for the midpoint as computed only where its rounding is negligible: far from the
    // origin (coordinates 2^48 times the surface's size, found by the fuzzer) the rounded midpoint
    // moved the surface by a good part of delta and made crossings. The sum's rounding error, exact
    // by TwoSum, bounds how far the computed midpoint is from the true one.
    double dev = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double x = M.position(a)[k], y = M.position(b)[k], sum = x + y, yy = sum - x;
      dev = std::max(dev, 0.5 * std::abs((x - (sum - yy)) + (y - yy)));
    }
    if (dev > 1e-6 * Delta)
    {
      S.hitPrecisionLimit = true;
      return false;
    }
  }
  const int fh = M.face(2 * e), fo = M.face(2 * e + 1);
  // Two faces with the same apex (a closed two-face "pillow"): the split would join v to the apex twice.
  if (fh != Invalid && fo != Invalid && M.to(M.next(2 * e)) == M.to(M.next(2 * e + 1)))
    return false;
  if (Recording)
  {
    // what the split changes: the two faces (their corners' rings), the input faces that name them
    // as witnesses (which get the halves too) and those witnesses
    for (int parent : { fh, fo })
      if (parent != Invalid)
      {
        addFace(*Recording, parent);
        for (int t : Refs[parent])
        {
          addInputFace(*Recording, t);
          for (int w : InWit[t])
            addFace(*Recording, w);
        }
      }
  }
  const VInfo vi = queryNear(mid, VI[a].F, VI[b].F);
  const int v = M.split(e, mid);
  VI.resize(M.vertexCapacity());
  VI[v] = vi;
  SplitFloor.resize(M.vertexCapacity(), -1.0);
  SplitFloor[v] = alpha;
  SplitCause.resize(M.vertexCapacity(), Invalid);
  Generation.resize(M.vertexCapacity(), 0);
  Generation[v] = gen;
  {
    const int nf = M.faceCapacity();
    FErr.resize(nf, 0.0);
    Refs.resize(nf);
    const auto& added = M.lastNewFaces(); // the half of fh (if any) first, then the half of fo
    size_t k = 0;
    for (int parent : { fh, fo })
    {
      if (parent == Invalid)
        continue;
      const int half = added[k++];
      FErr[half] = FErr[parent];
      gridRemove(parent);
      gridInsert(parent);
      gridInsert(half);
      std::vector<int> users;
      for (int t : Refs[parent])
      {
        auto& w = InWit[t];
        if (std::find(w.begin(), w.end(), parent) == w.end() ||
          std::find(w.begin(), w.end(), half) != w.end())
          continue;
        w.push_back(half);
        std::sort(w.begin(), w.end());
        users.push_back(t);
      }
      for (int t : users)
        Refs[half].push_back(t);
    }
    ++Ops;
  }
  ++S.splits;
  M.vertexFaces(v, TmpFaces);
  for (int g : TmpFaces)
    for (int u : M.faceVertices(g))
      markChanged(u);
  optimizeVertex(v, Theta);
  flipAround(v);
  if (!M.isDeletedFace(f))
    SplitCause[v] = f;
  return true;
}

} // namespace detail
} // namespace ebr
