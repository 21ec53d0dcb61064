// SPDX-License-Identifier: BSD-3-Clause
//
// The certified remesh-to-input bound of one triangle (section 2.1 of the paper, with bounds
// instead of samples).
#include "ebrDriver.h"


namespace ebr
{
namespace detail
{
// ================================================================================================
// Certified error measure (section 2.1 of the paper, with bounds instead of samples)

// Remesh-to-input: over a piece (a sub-triangle), max d(x, M_I) <= min_T max_i d(q_i, T) (the distance
// to one input triangle T is convex) and <= max_i d(q_i, M_I) + longest_edge / sqrt(3) (1-Lipschitz).
// Refinement is best first: the piece with the largest upper bound is split longest-edge next, so the
// maximum of the frontier's upper bounds is a valid bound at every moment. It stops when that maximum
// is within `limit` and within `tol` of the largest distance seen (a true lower bound), when a corner
// is farther than `limit` (a proven violation), or when depth or budget run out.
void Remesher::evalRemeshPiece(RPiece& pc, double limit, double tol, int lane) const
{
  Scratch& s = BoundScratch[lane];
  const Vec3* q = pc.Q;
  pc.Lower = std::max({ pc.I[0].D, pc.I[1].D, pc.I[2].D });
  double upper = pc.Lower + coverRadius(q[0], q[1], q[2]);
  // good enough already (or hopeless): the convexity bound cannot change the decision
  const double enough = std::max(pc.Lower + tol, pc.Lower);
  if ((upper <= limit && upper <= enough) || pc.Lower > limit)
  {
    pc.Upper = upper;
    return;
  }
  // candidates: the input faces closest to the corners (their edge neighbours were measured to cost
  // more than the refinement they save)
  int cand[3];
  int nc = 0;
  auto add = [&](int f) {
    if (f == Invalid)
      return;
    for (int i = 0; i < nc; ++i)
      if (cand[i] == f)
        return;
    cand[nc++] = f;
  };
  for (int j = 0; j < 3; ++j)
    add(pc.I[j].F);

  // distances of the corners to the candidates, computed once each when first needed
  double dist[3][3];
  for (int i = 0; i < nc; ++i)
    for (int j = 0; j < 3; ++j)
      dist[i][j] = pc.I[j].F == cand[i] ? pc.I[j].D : -1.0;
  auto get = [&](int i, int j) {
    if (dist[i][j] < 0)
      dist[i][j] = inputDistanceTo(q[j], cand[i]);
    return dist[i][j];
  };
  for (int i = 0; i < nc; ++i)
  {
    // a triangle can bound the piece only if every corner can be within `upper` of it
    const Vec3& c = InCenter[cand[i]];
    const double reach = InRadius[cand[i]] + upper;
    if ((q[0] - c).squaredNorm() > reach * reach || (q[1] - c).squaredNorm() > reach * reach ||
      (q[2] - c).squaredNorm() > reach * reach)
      continue;
    double m = 0;
    for (int j = 0; j < 3 && m < upper; ++j)
      m = std::max(m, get(i, j));
    upper = std::min(upper, m);
    if (upper <= limit && upper <= enough)
      break;
  }
  // Two adjacent input faces sharing the piece (it straddles their edge): a cut along their hinge
  // bounds the piece with each face on its side. Only tried where it can decide the certificate.
  if (upper > limit && nc >= 2 && pc.Lower <= limit)
  {
    for (int i = 0; i < nc && upper > limit; ++i)
      for (int k = i + 1; k < nc && upper > limit; ++k)
      {
        const int f1 = cand[i], f2 = cand[k];
        int edge = -1;
        for (int e = 0; e < 3; ++e)
          if (InAdj[f1][e] == f2)
            edge = e;
        if (edge < 0)
          continue;
        const auto& t1 = InputTris[f1];
        const Vec3 &e0 = InputPoints[t1[edge]], &e1 = InputPoints[t1[(edge + 1) % 3]], &p1 = InputPoints[t1[(edge + 2) % 3]];
        const auto& t2 = InputTris[f2];
        int opp = 0;
        while (opp < 2 && (t2[opp] == t1[edge] || t2[opp] == t1[(edge + 1) % 3]))
          ++opp;
        Vec3 normal;
        if (!hingePlane(e0, e1, p1, InputPoints[t2[opp]], normal))
          continue;
        const double r1[3] = { get(i, 0), get(i, 1), get(i, 2) };
        const double r2[3] = { get(k, 0), get(k, 1), get(k, 2) };
        const double b = cutBound(
          q, r1, r2, e0, normal, [&](const Vec3& x) { return inputDistanceTo(x, f1); },
          [&](const Vec3& x) { return inputDistanceTo(x, f2); }, limit);
        upper = std::min(upper, b);
      }
  }
  // The piece holds an input vertex u (the corners' closest input faces share it), where neither one
  // face nor a hinge bounds it short of refining to the size of delta: wedges around the axis
  // through u along the piece's normal, each bounded by its face of u's fan.
  if (upper > limit && nc >= 2 && pc.Lower <= limit)
  {
    const Vec3 n = (q[1] - q[0]).cross(q[2] - q[0]);
    for (int a = 0; a < 3 && upper > limit && std::isfinite(n.squaredNorm()) && n.squaredNorm() > 0; ++a)
    {
      const int u = InputTris[cand[0]][a];
      bool common = true;
      for (int i = 1; i < nc; ++i)
        common = common && (InputTris[cand[i]][0] == u || InputTris[cand[i]][1] == u || InputTris[cand[i]][2] == u);
      if (!common || InVFStart[u + 1] - InVFStart[u] > MaxFan)
        continue;
      // (where u is far from the piece's plane, the point of the piece on u's axis is about as far
      // from the fan and the bound cannot succeed: measured to cost more than it saves)
      if (std::abs(n.dot(InputPoints[u] - q[0])) > 0.5 * limit * std::sqrt(n.squaredNorm()))
        continue;
      FanTri fan[MaxFan];
      int nt = 0;
      for (int i = InVFStart[u]; i < InVFStart[u + 1]; ++i)
      {
        const int f = InVF[i];
        const auto& t = InputTris[f];
        const int k = t[0] == u ? 0 : t[1] == u ? 1 : 2;
        fan[nt++] = { InputPoints[t[(k + 1) % 3]], InputPoints[t[(k + 2) % 3]], f };
      }
      int used[4 * MaxFan], nused = 0;
      ++s.RFans;
      const double b = fanBound(
        q, InputPoints[u], n, fan, nt, [&](int f, const Vec3& x) { return inputDistanceTo(x, f); }, limit,
        used, nused);
      if (nused > 0)
      {
        s.RFanWins += b <= limit;
        upper = std::min(upper, b);
      }
    }
  }
  // The piece spans several input faces: the prism bound over the patch under it.
  if (!(upper <= limit && upper <= enough) && pc.Lower <= limit)
    upper = std::min(upper, prismBound(q, pc.I, upper, lane));
  pc.Upper = upper;
}

// Prism bound of a piece q over a patch of the input seen along q's normal n. Each patch face T
// bounds the part of q over it (clipToPrism: a convex polygon, at whose corners the convex d(., T) is
// largest), and the parts cover q if (1) some part is not empty and (2) every edge of a patch face
// whose projection may meet q's is shared with another patch face lying on its other side (both
// faces not edge-on). Proof of the cover: let U be the union of the patch faces' projections. A
// point of q in U is inside U: inside a face, or on an edge of type (2) (covered from both sides),
// or at a patch vertex inside q, all of whose edges then meet q, so its whole input fan is in the
// patch with each face on the other side of the edge from the last, turning one way by whole
// turns (its neighbourhood is covered). So q and U meet in a set both open and closed in q, which
// is connected: all of q. The patch grows from the corners' closest faces across edges that may
// meet q (at most MaxPatch faces: ebrGeometry.h, prismPatch). Every sign test it relies on is clear
// of rounding by a margin: the sides of each edge are tested with the lengths that edge and apex
// give (a second reader showed that one test per face, at its first corner, let a needle face's
// rounding hide a fold and certify 7e-9 where the distance is 0.4; TestCoreRemesh has the case).
// Returns Inf when it does not apply or its bound exceeds `stop`.
constexpr int MaxPatch = 48;
double Remesher::prismBound(const Vec3 q[3], const InputDistance ci[3], double stop, int lane) const
{
  Scratch& s = BoundScratch[lane];
  const Vec3 n = (q[1] - q[0]).cross(q[2] - q[0]);
  if (!(n.squaredNorm() > 0) || !std::isfinite(n.squaredNorm()))
    return Inf;
  ++s.RPrisms;
  if (s.PatchStampNow == std::numeric_limits<int>::max())
  {
    std::fill(s.PatchStamp.begin(), s.PatchStamp.end(), 0);
    s.PatchStampNow = 0;
  }
  const int seeds[3] = { ci[0].F, ci[1].F, ci[2].F };
  auto& patch = s.PatchFaces;
  if (!prismPatch(q, n, InputPoints, InputTris, InAdj, seeds, 3, MaxPatch, patch, s.PatchStamp, ++s.PatchStampNow))
    return Inf;
  double b = 0;
  bool any = false;
  for (int f : patch)
  {
    const auto& t = InputTris[f];
    Vec3 poly[16];
    const int np = clipToPrism(q, InputPoints[t[0]], InputPoints[t[1]], InputPoints[t[2]], n, poly);
    any = any || np > 0;
    for (int j = 0; j < np; ++j)
    {
      b = std::max(b, inputDistanceTo(poly[j], f));
      if (!(b <= stop))
        return Inf;
    }
  }
  if (!any)
    return Inf;
  ++s.RPrismWins;
  return b;
}

double Remesher::boundRemeshTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const InputDistance& ia,
  const InputDistance& ib, const InputDistance& ic, double limit, double tol, int lane) const
{
  Scratch& s = BoundScratch[lane];
  // best first: a heap of (upper bound, piece index into the pool)
  auto& pool = s.RPool;
  auto& heap = s.RHeap;
  pool.clear();
  heap.clear();
  auto less = [](const std::pair<double, int>& x, const std::pair<double, int>& y) {
    return x.first < y.first;
  };
  pool.emplace_back();
  RPiece& root = pool.back();
  root.Q[0] = a;
  root.Q[1] = b;
  root.Q[2] = c;
  root.I[0] = ia;
  root.I[1] = ib;
  root.I[2] = ic;
  root.Depth = 0;
  evalRemeshPiece(root, limit, tol, lane);
  ++s.RCalls;

  double lower = root.Lower;
  heap.emplace_back(root.Upper, 0);
  int budget = PieceBudget;
  while (true)
  {
    const RPiece& top = pool[heap.front().second];
    if (lower > limit)
    {
      ++s.RViol;
      return lower; // a point of the face is provably farther than the limit
    }
    if (top.Upper <= limit && top.Upper - lower <= tol)
      return top.Upper;
    if (top.Depth >= Opt.certifyDepth || budget <= 0)
    {
      ++s.RExhaust;
      return top.Upper;
    }
    std::pop_heap(heap.begin(), heap.end(), less);
    const RPiece pc = pool[heap.back().second];
    heap.pop_back();
    budget -= 1;
    s.RSplits += 1;
    // longest-edge bisection: slivers become well-shaped pieces instead of smaller slivers
    double best;
    const int e = longestEdge(pc.Q, best);
    const int i0 = e, i1 = (e + 1) % 3, i2 = (e + 2) % 3;
    const Vec3 m = 0.5 * (pc.Q[i0] + pc.Q[i1]);
    const InputDistance im = queryNear(m, pc.I[i0].F, pc.I[i1].F, pc.I[i2].F, true, lane);
    for (int k = 0; k < 2; ++k)
    {
      pool.emplace_back();
      RPiece& ch = pool.back();
      const int corner[3] = { k == 0 ? i0 : -1, k == 0 ? -1 : i1, i2 };
      for (int j = 0; j < 3; ++j)
      {
        ch.Q[j] = corner[j] < 0 ? m : pc.Q[corner[j]];
        ch.I[j] = corner[j] < 0 ? im : pc.I[corner[j]];
      }
      ch.Depth = pc.Depth + 1;
      evalRemeshPiece(ch, limit, tol, lane);
      lower = std::max(lower, ch.Lower);
      heap.emplace_back(ch.Upper, static_cast<int>(pool.size()) - 1);
      std::push_heap(heap.begin(), heap.end(), less);
    }
  }
}

} // namespace detail
} // namespace ebr
