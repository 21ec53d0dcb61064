// SPDX-License-Identifier: BSD-3-Clause
//
// The certified input-to-remesh bound of one input face against candidate remesh triangles.
#include "ebrDriver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace ebr
{
namespace detail
{
// One input face's bound against a candidate list (boundInputTriangle()): the pieces of its
// refinement, each with its candidate subset and their distances at its corners (in s.PIdx and
// s.PVal), and the bounds that certify a piece.
struct Remesher::InputFaceBounder
{
  Scratch& s;
  const std::vector<Cand>& cands;
  const double limit;
  const Box* keep;
  const double keepR; // (the face's old bound, with `keep`)
  Vec3 faceNormal3;   // (not unit)
  bool haveNormal = false;

  // A corner entry only has to be exact where it can decide something: at or below `limit`. Above
  // it, any value in (limit, true distance] leads to the same decisions (see above). So where a
  // cheap lower bound of the distance already exceeds the limit, that bound is stored instead: the
  // bounding sphere at the root, and at a midpoint the parent corners' entries minus the distance to
  // them.
  double entry(const Cand& c, const Vec3& x, double lb)
  {
    ++s.IEntries;
    if (lb > limit)
      return lb;
    ++s.IExact;
    return c.distance(x);
  }

  // Root corners: full rows, shared between the input faces of one certify() call (sharedRows).
  void rootRows(const std::array<int, 3>& T, const std::vector<Vec3>& points, bool sharedRows, int vrow);

  // A kept piece (see boundInputTriangle()'s declaration): every point x of it is farther than r = Certs.inputBound(t) from the
  // replaced faces. Before the proposal, some face of Certs.witnesses(t) was within r of x (the old
  // certificate); that face is then not replaced, so it still is, and the old bound r holds at x
  // with the old witnesses that stay. (The box test is a lower bound of that distance, with a
  // margin for its rounding.)
  bool keptPiece(const Vec3 q[3]) const
  {
    if (!keep)
      return false;
    for (int a = 0; a < 3; ++a)
    {
      const double lo = std::min({ q[0][a], q[1][a], q[2][a] });
      const double hi = std::max({ q[0][a], q[1][a], q[2][a] });
      const double slack = keepR +
        1e-12 * (std::abs(lo) + std::abs(hi) + std::abs(keep->Lo[a]) + std::abs(keep->Hi[a]));
      if (lo - keep->Hi[a] > slack || keep->Lo[a] - hi > slack)
        return true;
    }
    return false;
  }

  void makePiece(IPiece& pc, const Vec3 q[3], const double* const src[3], const int* idx, int n, int stride);
  void hingeCut(IPiece& pc, const Vec3 q[3], const double* const src[3], int stride, double lower,
    const int arg[3], const int argK[3]) const;
  void wedgeCut(IPiece& pc, const Vec3 q[3], const int* idx, int n, double lower, const int arg[3]);
};

void Remesher::InputFaceBounder::rootRows(
  const std::array<int, 3>& T, const std::vector<Vec3>& points, bool sharedRows, int vrow)
{
  const int nc = static_cast<int>(cands.size());
  s.RootRows.resize(3 * static_cast<size_t>(nc));
  for (int j = 0; j < 3; ++j)
  {
    const int v = T[j];
    double* row = &s.RootRows[j * static_cast<size_t>(nc)];
    if (sharedRows)
    {
      if (s.VRowStamp.size() != points.size())
      {
        s.VRowStamp.assign(points.size(), 0);
        s.VRowOffset.assign(points.size(), 0);
      }
      if (s.VRowBase != vrow)
      {
        s.VRowBase = vrow;
        s.VRowData.clear();
      }
      if (s.VRowStamp[v] == vrow)
      {
        std::copy_n(s.VRowData.begin() + s.VRowOffset[v], nc, row);
        continue;
      }
    }
    const Vec3& x = points[v];
    for (int i = 0; i < nc; ++i)
      row[i] = entry(cands[i], x, (x - cands[i].Center).norm() - cands[i].Radius);
    if (sharedRows)
    {
      // first use of this corner in this certify() call: keep its row
      s.VRowOffset[v] = static_cast<int>(s.VRowData.size());
      s.VRowData.insert(s.VRowData.end(), row, row + nc);
      s.VRowStamp[v] = vrow;
    }
  }
}

// A piece with corners q, from the parent's subset idx[0..n) and its entries src[j][k] at the
// piece's corner j: bounds, witnesses and the kept subset (appended to s.PIdx / s.PVal).
void Remesher::InputFaceBounder::makePiece(
  IPiece& pc, const Vec3 q[3], const double* const src[3], const int* idx, int n, int stride)
{
  for (int j = 0; j < 3; ++j)
    pc.Q[j] = q[j];
  pc.Kept = keptPiece(q);
  if (pc.Kept)
  {
    pc.Off = static_cast<int>(s.PIdx.size());
    pc.N = pc.FanOff = pc.FanN = 0;
    pc.W[0] = pc.W[1] = pc.W[2] = Invalid;
    pc.Lower = 0;
    pc.Upper = keepR;
    return;
  }
  const double cover = coverRadius(q[0], q[1], q[2]);
  if (s.PIdx.capacity() < s.PIdx.size() + n)
    s.PIdx.reserve(std::max(2 * s.PIdx.capacity(), s.PIdx.size() + n));
  if (s.PVal.capacity() < s.PVal.size() + 3 * static_cast<size_t>(n))
    s.PVal.reserve(std::max(2 * s.PVal.capacity(), s.PVal.size() + 3 * static_cast<size_t>(n)));
  pc.Off = static_cast<int>(s.PIdx.size());
  pc.FanOff = pc.FanN = 0;
  double m[3] = { Inf, Inf, Inf };
  int arg[3] = { 0, 0, 0 }, argK[3] = { 0, 0, 0 };
  double conv = Inf;
  int convArg = 0;
  for (int k = 0; k < n; ++k)
  {
    const double a = src[0][k * stride], b = src[1][k * stride], c = src[2][k * stride];
    const int i = idx[k];
    if (a < m[0])
    {
      m[0] = a;
      arg[0] = i;
      argK[0] = k;
    }
    if (b < m[1])
    {
      m[1] = b;
      arg[1] = i;
      argK[1] = k;
    }
    if (c < m[2])
    {
      m[2] = c;
      arg[2] = i;
      argK[2] = k;
    }
    const double mx = std::max({ a, b, c });
    if (mx < conv)
    {
      conv = mx;
      convArg = i;
    }
    if (std::min({ a, b, c }) - cover > limit)
      continue; // above the limit everywhere on the piece
    s.PIdx.push_back(i);
    s.PVal.push_back(a);
    s.PVal.push_back(b);
    s.PVal.push_back(c);
  }
  pc.N = static_cast<int>(s.PIdx.size()) - pc.Off;
  const double lower = std::max({ m[0], m[1], m[2] });
  const double lip = lower + cover;
  pc.Lower = lower;
  if (conv <= lip)
  {
    pc.Upper = conv;
    pc.W[0] = pc.W[1] = pc.W[2] = convArg;
  }
  else
  {
    pc.Upper = lip;
    pc.W[0] = arg[0];
    pc.W[1] = arg[1];
    pc.W[2] = arg[2];
  }
  hingeCut(pc, q, src, stride, lower, arg, argK);
  wedgeCut(pc, q, idx, n, lower, arg);
}

void Remesher::InputFaceBounder::hingeCut(IPiece& pc, const Vec3 q[3], const double* const src[3],
  int stride, double lower, const int arg[3], const int argK[3]) const
{
  // The piece straddles the common edge of two candidates (the closest ones of its corners): a cut
  // along their hinge, each candidate on its side. Only tried where it can decide the certificate.
  if (pc.Upper > limit && lower <= limit)
    for (int a = 0; a < 3 && pc.Upper > limit; ++a)
      for (int b = a + 1; b < 3 && pc.Upper > limit; ++b)
      {
        const int i1 = arg[a], i2 = arg[b];
        if (i1 == i2 || (b == 2 && arg[1] == i2 && a == 0 && arg[0] == arg[1]))
          continue;
        const Cand &c1 = cands[i1], &c2 = cands[i2];
        const Vec3* v1[3] = { &c1.A, &c1.B, &c1.C };
        const Vec3* v2[3] = { &c2.A, &c2.B, &c2.C };
        int shared = 0, s1[2] = { 0, 0 }, own1 = 3, own2 = 3;
        bool in2[3] = { false, false, false };
        for (int x = 0; x < 3; ++x)
        {
          bool found = false;
          for (int y = 0; y < 3; ++y)
            if (*v1[x] == *v2[y])
            {
              found = true;
              in2[y] = true;
            }
          if (found && shared < 2)
            s1[shared++] = x;
          else if (!found)
            own1 = x;
        }
        for (int y = 0; y < 3; ++y)
          if (!in2[y])
            own2 = y;
        Vec3 normal;
        if (shared != 2 || own1 == 3 || own2 == 3 ||
          !hingePlane(*v1[s1[0]], *v1[s1[1]], *v1[own1], *v2[own2], normal))
          continue;
        const int k1 = argK[a], k2 = argK[b];
        const double r1[3] = { src[0][k1 * stride], src[1][k1 * stride], src[2][k1 * stride] };
        const double r2[3] = { src[0][k2 * stride], src[1][k2 * stride], src[2][k2 * stride] };
        const double bnd = cutBound(
          q, r1, r2, *v1[s1[0]], normal,
          [&](const Vec3& x) { return c1.distance(x); },
          [&](const Vec3& x) { return c2.distance(x); }, limit);
        if (bnd < pc.Upper)
        {
          pc.Upper = bnd;
          pc.W[0] = pc.W[2] = i1;
          pc.W[1] = i2;
        }
      }
}

void Remesher::InputFaceBounder::wedgeCut(
  IPiece& pc, const Vec3 q[3], const int* idx, int n, double lower, const int arg[3])
{
  // The piece holds a remesh vertex v (its corners' closest candidates share it), where neither
  // one candidate nor a hinge bounds it short of refining to the size of delta: a partition into
  // wedges around the axis through v along the input face's normal, each bounded by its fan
  // triangle. The triangles of the wedges that meet the piece are its witnesses.
  if (pc.Upper > limit && lower <= limit && haveNormal)
  {
    const Cand& c0 = cands[arg[0]];
    const Vec3* vs[3] = { &c0.A, &c0.B, &c0.C };
    auto has = [](const Cand& c, const Vec3& x) { return c.A == x || c.B == x || c.C == x; };
    for (int a = 0; a < 3 && pc.Upper > limit; ++a)
    {
      const Vec3 v = *vs[a];
      if (!has(cands[arg[1]], v) || !has(cands[arg[2]], v))
        continue;
      FanTri fan[MaxFan];
      int nt = 0;
      bool ok = true;
      for (int k = 0; k < n && ok; ++k)
      {
        const Cand& c = cands[idx[k]];
        const Vec3 *o1, *o2;
        if (c.A == v)
          o1 = &c.B, o2 = &c.C;
        else if (c.B == v)
          o1 = &c.C, o2 = &c.A;
        else if (c.C == v)
          o1 = &c.A, o2 = &c.B;
        else
          continue;
        ok = nt < MaxFan;
        if (ok)
          fan[nt++] = { *o1, *o2, idx[k] };
      }
      if (!ok)
        continue;
      ++s.IFans;
      int used[4 * MaxFan], nused = 0;
      const double bnd = fanBound(
        q, v, faceNormal3, fan, nt, [&](int id, const Vec3& x) { return cands[id].distance(x); },
        limit, used, nused);
      s.IFanWins += nused > 0 && bnd <= limit;
      if (nused > 0 && bnd < pc.Upper)
      {
        pc.Upper = bnd;
        pc.W[0] = pc.W[1] = pc.W[2] = used[0];
        pc.FanOff = static_cast<int>(s.FanWit.size());
        pc.FanN = nused;
        s.FanWit.insert(s.FanWit.end(), used, used + nused);
      }
    }
  }
}

// Input-to-remesh: the same two bounds with the roles swapped, against a candidate set of remesh
// triangles (a subset of the remesh: distances to it can only be larger, the safe side), best first
// as above. The witnesses are the candidates the final frontier's bounds rest on.
//
// Each piece keeps its own candidate subset, with the candidates' distances at its three corners.
// A candidate is dropped from a piece (and so from all its sub-pieces) once its distance is provably
// above the limit everywhere on the piece: smallest corner entry minus the cover radius (the
// distance to a triangle is 1-Lipschitz, and every point of the piece is within the cover radius of
// a corner). Such a candidate cannot make any decision there: a piece is certified only by entries
// at or below the limit, and where a corner's nearest candidate is above the limit the violation
// is proven whichever candidates are kept. So which pieces are certified, hence the decision and,
// on success, the bound and the witnesses, are those of the full candidate set (only the value
// returned for a failure may differ), and a piece costs its local candidates, not all of them (an
// input face under hundreds of small remesh faces was measured at 2 million entries per
double Remesher::boundInputTriangle(int t, const std::vector<Cand>& cands, double limit, double tol,
  std::vector<int>& witnesses, int lane, bool sharedRows, int vrow, const Box* keep, bool* kept)
{
  Scratch& s = BoundScratch[lane];
  const int nc = static_cast<int>(cands.size());
  witnesses.clear();
  if (nc == 0)
    return Inf;
  InputFaceBounder bounder{ s, cands, limit, keep, keep ? Certs.inputBound(t) : 0 };
  const auto& T = InputTris[t];
  bounder.rootRows(T, InputPoints, sharedRows, vrow);
  if (s.RootIdx.size() < static_cast<size_t>(nc))
  {
    const int old = static_cast<int>(s.RootIdx.size());
    s.RootIdx.resize(nc);
    for (int i = old; i < nc; ++i)
      s.RootIdx[i] = i;
  }
  s.PIdx.clear();
  s.PVal.clear();
  s.FanWit.clear();
  const Vec3 faceNormal3 = (InputPoints[T[1]] - InputPoints[T[0]]).cross(InputPoints[T[2]] - InputPoints[T[0]]);
  const bool haveNormal =
    faceNormal3.squaredNorm() > 0 && std::isfinite(faceNormal3.squaredNorm());
  bounder.faceNormal3 = faceNormal3;
  bounder.haveNormal = haveNormal;
  auto less = [](const IPiece& x, const IPiece& y) { return x.Upper < y.Upper; };
  auto& heap = s.Heap;
  heap.clear();
  IPiece root;
  {
    const Vec3 q[3] = { InputPoints[T[0]], InputPoints[T[1]], InputPoints[T[2]] };
    const double* src[3] = { &s.RootRows[0], &s.RootRows[nc], &s.RootRows[2 * static_cast<size_t>(nc)] };
    root.Depth = 0;
    bounder.makePiece(root, q, src, s.RootIdx.data(), nc, 1);
  }
  ++s.ICalls;
  double lower = root.Lower;
  heap.push_back(root);
  int budget = PieceBudget;
  double result;
  while (true)
  {
    const IPiece& top = heap.front();
    if (lower > limit)
      return lower;
    if (top.Kept || (top.Upper <= limit && top.Upper - lower <= tol) || top.Depth >= Opt.certifyDepth ||
      budget <= 0)
    {
      result = top.Upper;
      break;
    }
    std::pop_heap(heap.begin(), heap.end(), less);
    const IPiece pc = heap.back();
    heap.pop_back();
    budget -= 1;
    ++s.ISplits;
    double best;
    const int e = longestEdge(pc.Q, best);
    const int i0 = e, i1 = (e + 1) % 3, i2 = (e + 2) % 3;
    const Vec3 mid = 0.5 * (pc.Q[i0] + pc.Q[i1]);
    const double half = 0.5 * std::sqrt(best);
    // the midpoint's entries for the parent's subset; the parent's stay where they are (s.PVal only
    // grows within this call, and its storage is reserved before the children are appended)
    // (stored with the stride of s.PVal, 3)
    s.MidVal.resize(3 * static_cast<size_t>(pc.N));
    const int* idx = &s.PIdx[pc.Off];
    const double* pv = &s.PVal[3 * static_cast<size_t>(pc.Off)];
    for (int k = 0; k < pc.N; ++k)
      s.MidVal[3 * k] = bounder.entry(cands[idx[k]], mid, std::max(pv[3 * k + i0], pv[3 * k + i1]) - half);
    if (s.PIdx.capacity() < s.PIdx.size() + 2 * static_cast<size_t>(pc.N))
      s.PIdx.reserve(std::max(2 * s.PIdx.capacity(), s.PIdx.size() + 2 * static_cast<size_t>(pc.N)));
    if (s.PVal.capacity() < s.PVal.size() + 6 * static_cast<size_t>(pc.N))
      s.PVal.reserve(std::max(2 * s.PVal.capacity(), s.PVal.size() + 6 * static_cast<size_t>(pc.N)));
    idx = &s.PIdx[pc.Off];
    pv = &s.PVal[3 * static_cast<size_t>(pc.Off)];
    const Vec3 q0[3] = { pc.Q[i0], mid, pc.Q[i2] }, q1[3] = { mid, pc.Q[i1], pc.Q[i2] };
    const double* s0[3] = { pv + i0, s.MidVal.data(), pv + i2 };
    const double* s1[3] = { s.MidVal.data(), pv + i1, pv + i2 };
    IPiece ch[2];
    bounder.makePiece(ch[0], q0, s0, idx, pc.N, 3);
    bounder.makePiece(ch[1], q1, s1, idx, pc.N, 3);
    for (auto& k : ch)
    {
      k.Depth = pc.Depth + 1;
      lower = std::max(lower, k.Lower);
      heap.push_back(k);
      std::push_heap(heap.begin(), heap.end(), less);
    }
  }
  if (result > limit)
    return result;
  for (const auto& pc : heap)
  {
    if (pc.Kept)
    {
      *kept = true;
      continue;
    }
    for (int w : pc.W)
      witnesses.push_back(cands[w].Ref);
    for (int k = 0; k < pc.FanN; ++k)
      witnesses.push_back(cands[s.FanWit[pc.FanOff + k]].Ref);
  }
  std::sort(witnesses.begin(), witnesses.end());
  witnesses.erase(std::unique(witnesses.begin(), witnesses.end()), witnesses.end());
  return result;
}

} // namespace detail
} // namespace ebr
