// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrBoundGeometry.h
 * @brief The geometry of the certified bounds: hinge cuts between two faces, wedges around a
 *        vertex's axis, prisms over a patch of faces (each convex part bounded at its corners).
 */
#ifndef ebrBoundGeometry_h
#define ebrBoundGeometry_h

#include "ebrGeometry.h"

namespace ebr
{
/**
 * Normal of a plane through the common edge (e0, e1) of two triangles with third corners p1 and p2,
 * bisecting their dihedral angle: near the edge, points on its positive side are closer to the first
 * triangle. False when degenerate (then no plane is proposed). Any plane makes cutBound() valid; this
 * one makes it tight.
 */
inline bool hingePlane(const Vec3& e0, const Vec3& e1, const Vec3& p1, const Vec3& p2, Vec3& normal)
{
  const Vec3 u = e1 - e0;
  const double uu = u.squaredNorm();
  if (!(uu > 0))
    return false;
  const Vec3 w1 = (p1 - e0) - ((p1 - e0).dot(u) / uu) * u, w2 = (p2 - e0) - ((p2 - e0).dot(u) / uu) * u;
  const double l1 = w1.norm(), l2 = w2.norm();
  if (!(l1 > 0 && l2 > 0))
    return false;
  normal = w1 / l1 - w2 / l2;
  return normal.squaredNorm() > 1e-12;
}

/**
 * Upper bound of min(f1, f2) over the triangle q, for convex f1, f2 (distances to two triangles),
 * from a cut by the plane (o, m): on the part m.(x - o) >= 0 it uses f1, on the other part f2. Each
 * part is a convex polygon whose corners are triangle corners and the points where the plane crosses
 * an edge, so its maximum is at those corners. r1, r2: f1, f2 at the triangle corners. Stops early
 * once the bound exceeds `stop`.
 */
template <class F1, class F2>
inline double cutBound(const Vec3 q[3], const double r1[3], const double r2[3], const Vec3& o,
  const Vec3& m, F1&& f1, F2&& f2, double stop)
{
  double s[3], b = 0;
  for (int i = 0; i < 3; ++i)
  {
    s[i] = m.dot(q[i] - o);
    if (s[i] >= 0)
      b = std::max(b, r1[i]);
    if (s[i] <= 0)
      b = std::max(b, r2[i]);
  }
  for (int i = 0; i < 3 && b <= stop; ++i)
  {
    const int j = (i + 1) % 3;
    if ((s[i] > 0 && s[j] < 0) || (s[i] < 0 && s[j] > 0))
    {
      const Vec3 x = q[i] + (s[i] / (s[i] - s[j])) * (q[j] - q[i]);
      b = std::max(b, f1(x));
      if (b <= stop)
        b = std::max(b, f2(x));
    }
  }
  return b;
}

/**
 * One Sutherland-Hodgman clip of the polygon poly (np corners) to the side val >= 0, val[j] the side
 * value of corner j: the kept corners and the crossings, in order, into out. Returns their number
 * (np + 1 at most for a convex polygon in exact arithmetic, 2 np whatever the signs).
 */
inline int clipToSide(const Vec3* poly, int np, const double* val, Vec3* out)
{
  int nt = 0;
  for (int j = 0; j < np; ++j)
  {
    const int l = j + 1 == np ? 0 : j + 1;
    if (val[j] >= 0)
      out[nt++] = poly[j];
    if ((val[j] > 0 && val[l] < 0) || (val[j] < 0 && val[l] > 0))
      out[nt++] = poly[j] + (val[j] / (val[j] - val[l])) * (poly[l] - poly[j]);
  }
  return nt;
}

/**
 * Upper bound of the distance from the triangle q to a fan of triangles around the point o, from a
 * partition of space into wedges around the axis (o, n): wedge s lies between the half-planes from
 * the axis through w[s] and through w[(s + 1) % k], and its part of q is bounded by f(s, x), a
 * convex function (the distance to the fan triangle (o, w[s], w[s + 1])). Each part is a convex
 * polygon (q clipped by the two planes of its wedge), so its maximum is at the polygon's corners.
 * The wedges cover space only if the w are in strictly increasing angle around n and each wedge
 * spans less than half a turn: fanWedges() makes such rays. Which convex function bounds which
 * wedge does not matter for the bound to hold (any triangle of the remesh is an upper bound of the
 * distance to it), only for it to be tight. Stops early once the bound exceeds `stop`. meets[s]
 * (optional, k entries): whether wedge s meets q, i.e. whether the bound rests on its function.
 */
template <class F>
inline double wedgeBound(const Vec3 q[3], const Vec3& o, const Vec3& n, const Vec3* w, int k, F&& f,
  double stop, bool* meets = nullptr)
{
  double b = 0;
  if (meets)
    std::fill(meets, meets + k, false); // (a wedge not reached after an early stop: not known)
  for (int s = 0; s < k && b <= stop; ++s)
  {
    // q clipped by side(w[s]) >= 0 and side(w[s + 1]) <= 0, side(u)(x) = ((u - o) x (x - o)) . n
    // (room for 12: rounding can add corners beyond the 5 of exact arithmetic, see clipToPrism)
    Vec3 poly[12], tmp[12];
    int np = 3;
    for (int j = 0; j < 3; ++j)
      poly[j] = q[j];
    for (int cut = 0; cut < 2 && np > 0; ++cut)
    {
      const Vec3 axis = (cut == 0 ? w[s] : w[(s + 1) % k]) - o;
      const double sign = cut == 0 ? 1.0 : -1.0;
      double val[12];
      for (int j = 0; j < np; ++j)
        val[j] = sign * axis.cross(poly[j] - o).dot(n);
      np = clipToSide(poly, np, val, tmp);
      for (int j = 0; j < np; ++j)
        poly[j] = tmp[j];
    }
    if (meets)
      meets[s] = np > 0;
    for (int j = 0; j < np && b <= stop; ++j)
      b = std::max(b, f(s, poly[j]));
  }
  return b;
}

/**
 * The wedges around the axis (o, n) through the points w[0..k) (k >= 2, at most 16), for
 * wedgeBound(): the points sorted by angle around n, plus a ray in the middle of every gap of half a
 * turn or more, so that every wedge spans less than half a turn and together they cover space once.
 * Wedge s starts at rays[s]; first[s] and second[s] are the indices of the two w whose gap holds it
 * (the same two for both halves of a split gap). Returns the number of wedges, or 0 when no such
 * partition exists (a zero normal, a point on the axis, two points in one direction).
 */
inline int fanWedges(
  const Vec3& o, const Vec3& n, const Vec3* w, int k, Vec3* rays, int* first, int* second)
{
  constexpr int MaxIn = 16;
  if (k < 2 || k > MaxIn || !(n.squaredNorm() > 0))
    return 0;
  const Vec3 nn = n.normalized();
  Vec3 e1 = (w[0] - o) - (w[0] - o).dot(nn) * nn;
  if (!(e1.squaredNorm() > 0))
    return 0;
  e1.normalize();
  const Vec3 e2 = nn.cross(e1);
  // sorted by a pseudo-angle in [0, 4), monotonic in the angle (no trigonometry)
  double ang[MaxIn], px[MaxIn], py[MaxIn], len[MaxIn];
  int order[MaxIn];
  for (int i = 0; i < k; ++i)
  {
    const double x = (w[i] - o).dot(e1), y = (w[i] - o).dot(e2), l = std::abs(x) + std::abs(y);
    if (!(l > 0))
      return 0; // on the axis
    len[i] = l;
    px[i] = x / l;
    py[i] = y / l;
    ang[i] = y >= 0 ? 1 - px[i] : 3 + px[i];
    order[i] = i;
  }
  std::sort(order, order + k, [&](int a, int b) { return ang[a] < ang[b]; });
  int m = 0;
  for (int i = 0; i < k; ++i)
  {
    const int a = order[i], b = order[(i + 1) % k];
    rays[m] = w[a];
    first[m] = a;
    second[m++] = b;
    // a gap of half a turn or more: a ray in its middle
    const double turn = px[a] * py[b] - py[a] * px[b]; // sin of the gap, up to a positive factor
    if (!(turn > 1e-9))
    {
      const double la = std::hypot(px[a], py[a]), lb = std::hypot(px[b], py[b]);
      const double ux = px[a] / la, uy = py[a] / la, vx = px[b] / lb, vy = py[b] / lb;
      double mx = ux + vx, my = uy + vy;
      if (turn < -1e-9 && mx * mx + my * my > 1e-12)
      {
        mx = -mx; // more than half a turn: the middle is opposite the two rays' mean
        my = -my;
      }
      else
      {
        mx = -uy; // half a turn (or the same direction: then rejected below): a quarter turn on
        my = ux;
      }
      // (at the fan's own size from o, not at a unit distance: a point o + unit vector rounds
      // differently at every scale of the coordinates, and vanishes into o far from the origin)
      rays[m] = o + (0.5 * (len[a] + len[b])) * (mx * e1 + my * e2);
      first[m] = a;
      second[m++] = b;
    }
  }
  for (int s = 0; s < m; ++s)
    if (!((rays[s] - o).cross(rays[(s + 1) % m] - o).dot(n) > 0))
      return 0; // the same direction twice, or still half a turn (rounding)
  return m;
}

/**
 * Completes the wedges of fanWedges() (m of them, at most 32) for wedgeBound() where some have no
 * fan triangle (cand[s] < 0: a gap, at a boundary or where a fan triangle is not a candidate). Every
 * gap wedge is split in the middle, and a run of gap wedges takes the candidate of the wedge before
 * it for its first half and of the wedge after it for its second half, so that points of a gap next
 * to a fan triangle (a piece touching the gap by rounding) are bounded by that triangle. rays and
 * cand must hold 2 m entries. Returns the new number of wedges, 0 if no wedge has a candidate (or a
 * ray lies on the axis).
 */
inline int fillFanGaps(const Vec3& o, const Vec3& n, Vec3* rays, int* cand, int m)
{
  constexpr int Max = 64;
  bool any = false;
  for (int s = 0; s < m; ++s)
    any = any || cand[s] >= 0;
  if (!any || m > Max / 2)
    return 0;
  const Vec3 nn = n.normalized();
  // the in-plane offset of x from o, and its length
  auto offset = [&](const Vec3& x, double& l) {
    Vec3 d = x - o;
    d -= d.dot(nn) * nn;
    l = d.norm();
    return d;
  };
  Vec3 r[Max];
  int c[Max], k = 0;
  for (int s = 0; s < m; ++s)
  {
    r[k] = rays[s];
    c[k++] = cand[s];
    if (cand[s] < 0)
    {
      // (each wedge spans less than half a turn, so the sum of the two unit directions is strictly
      // inside it; it is placed at the rays' own distance from o, which keeps the result
      // homogeneous in the coordinates: see fanWedges)
      double la, lb;
      const Vec3 da = offset(rays[s], la), db = offset(rays[(s + 1) % m], lb);
      if (!(la > 0 && lb > 0))
        return 0; // (a ray on the axis: not from fanWedges)
      r[k] = o + (0.5 * (la + lb)) * (da / la + db / lb);
      c[k++] = -1;
    }
  }
  for (int i = 0; i < k; ++i)
  {
    const int before = (i + k - 1) % k;
    if (c[i] >= 0 || c[before] < 0)
      continue;
    int len = 0;
    while (c[(i + len) % k] < 0)
      ++len;
    const int prev = c[before], next = c[(i + len) % k];
    for (int t = 0; t < len; ++t)
      c[(i + t) % k] = t < len / 2 ? prev : next;
  }
  for (int s = 0; s < k; ++s)
  {
    rays[s] = r[s];
    cand[s] = c[s];
  }
  return k;
}

/**
 * The part of the triangle q whose lines along n meet the triangle (a, b, c): q clipped by the three
 * planes through the edges of (a, b, c) parallel to n (the prism over the triangle). poly gets the
 * convex polygon (at most 6 corners in exact arithmetic; room for 16 needed); returns its number of
 * corners, 0 when it is empty or when (a, b, c) is edge-on to n. (Rounding can make the sign pattern
 * of a clip non-convex and add corners; a clip that could then overflow is skipped, which keeps a
 * larger part: still bounded by the same convex function at its corners, so the bound stays valid.)
 */
inline int clipToPrism(const Vec3 q[3], const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n, Vec3* poly)
{
  const double orient = (b - a).cross(c - a).dot(n);
  if (!(orient != 0))
    return 0;
  const double sign = orient > 0 ? 1.0 : -1.0;
  const Vec3 t[3] = { a, b, c };
  Vec3 tmp[16];
  int np = 3;
  for (int j = 0; j < 3; ++j)
    poly[j] = q[j];
  for (int e = 0; e < 3 && np > 0 && np <= 8; ++e)
  {
    // side of x: (edge x (x - t[e])) . n = (n x edge) . (x - t[e])
    const Vec3 m = sign * n.cross(t[e == 2 ? 0 : e + 1] - t[e]);
    double val[16];
    for (int j = 0; j < np; ++j)
      val[j] = m.dot(poly[j] - t[e]);
    np = clipToSide(poly, np, val, tmp);
    for (int j = 0; j < np; ++j)
      poly[j] = tmp[j];
  }
  return np;
}

/**
 * Whether a segment (e0, e1) may meet the triangle q seen along n (both projected to a plane normal
 * to n): false only when one of the four candidate separating lines (q's edges, the segment's line)
 * separates them by more than a margin of 1e-9 of their size, so a true "meets" is never answered
 * false. Values are taken relative to q[0], so that the rounding is that of local differences, not
 * of the coordinates (far from the origin these differ by orders of magnitude). The three axes of
 * q's edges are computed once per triangle.
 */
struct SeparationAlong
{
  SeparationAlong(const Vec3 q[3], const Vec3& n)
    : O(q[0])
    , N(n)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 e = q[(k + 1) % 3] - q[k];
      L2 = std::max(L2, e.squaredNorm());
      M[k] = e.cross(n);
      D[k] = q[k] - q[0];
      ML[k] = M[k].norm();
    }
    for (int k = 0; k < 3; ++k)
    {
      const double t1 = M[k].dot(D[1]), t2 = M[k].dot(D[2]);
      Lo[k] = std::min({ 0.0, t1, t2 });
      Hi[k] = std::max({ 0.0, t1, t2 });
    }
  }
  bool mayMeet(const Vec3& e0, const Vec3& e1) const
  {
    const Vec3 a = e0 - O, b = e1 - O, d = e1 - e0;
    const double size = std::sqrt(std::max(L2, d.squaredNorm()));
    for (int k = 0; k < 3; ++k)
    {
      const double margin = 1e-9 * size * ML[k];
      const double s0 = M[k].dot(a), s1 = M[k].dot(b);
      if (std::max(s0, s1) < Lo[k] - margin || Hi[k] < std::min(s0, s1) - margin)
        return false;
    }
    const Vec3 m = d.cross(N);
    const double margin = 1e-9 * size * m.norm();
    const double s = m.dot(a); // (the segment's own value, at both ends)
    const double t0 = -s, t1 = m.dot(D[1]) - s, t2 = m.dot(D[2]) - s;
    return !(std::max({ t0, t1, t2 }) < -margin || std::min({ t0, t1, t2 }) > margin);
  }
  Vec3 O, N, M[3], D[3];
  double ML[3], Lo[3], Hi[3], L2 = 0;
};

inline bool segmentMayMeetAlong(const Vec3& e0, const Vec3& e1, const Vec3 q[3], const Vec3& n)
{
  return SeparationAlong(q, n).mayMeet(e0, e1);
}

/**
 * The patch of a prism bound (Remesher::prismBound): the faces of the mesh (P, T, adjacency Adj,
 * Adj[f][e] the face across edge (T[f][e], T[f][e + 1]) or -1) that the piece q needs, seen along n
 * (q's normal), grown from the `seeds` across every edge that may meet q (SeparationAlong). True
 * when the patch provably covers q: every patch face is clear of edge-on, and every edge of a patch
 * face that may meet q has a face across it lying on its other side, both sides' orientation tests
 * clear of rounding (a margin of 1e-9 of the lengths they are products of). Then the parts of q over
 * the patch faces (clipToPrism) cover q as soon as one of them is not empty (proof at prismBound).
 * False on a boundary, a fold, an edge-on face or more than maxPatch faces. patch gets the faces;
 * stamp (one entry per face) marks them with `now` or -now; now > 0, and neither now nor -now may
 * be an entry before (a caller counting now up from 1, entries 0 or +-earlier counts, is fine).
 */
inline bool prismPatch(const Vec3 q[3], const Vec3& n, const std::vector<Vec3>& P,
  const std::vector<std::array<int, 3>>& T, const std::vector<std::array<int, 3>>& Adj, const int* seeds,
  int ns, int maxPatch, std::vector<int>& patch, std::vector<int>& stamp, int now)
{
  patch.clear();
  const double nl = std::sqrt(n.squaredNorm());
  if (!(nl > 0) || !std::isfinite(nl))
    return false;
  const SeparationAlong apart(q, n);
  for (int j = 0; j < ns; ++j)
    if (seeds[j] >= 0 && stamp[seeds[j]] != now)
    {
      stamp[seeds[j]] = now;
      patch.push_back(seeds[j]);
    }
  // side of p from the edge (e0, e1) seen along n, 0 where rounding could decide it:
  // |v| > 1e-9 |d| |u| |n|, compared squared; a margin that underflows to 0 (tiny faces under a
  // large q: a second reader's case) refuses, as the sign would be rounding noise
  const double nl2 = nl * nl;
  auto side = [&](const Vec3& e0, const Vec3& e1, const Vec3& p) {
    const Vec3 d = e1 - e0, u = p - e0;
    const double v = d.cross(u).dot(n);
    const double margin2 = 1e-18 * d.squaredNorm() * u.squaredNorm() * nl2;
    if (!(margin2 > 0) || !(v * v > margin2))
      return 0;
    return v > 0 ? 1 : -1;
  };
  // stamp (now > 0): now for a face taken into the patch, -now once its edges are checked. An edge
  // shared by two patch faces is checked once, from the face checked first. From the other face the
  // test would read the edge the other way round (other rounding, the margin at the other end), but
  // either test alone certifies the signs of the same two exact quantities.
  for (size_t i = 0; i < patch.size(); ++i)
  {
    const int f = patch[i];
    const auto& t = T[f];
    stamp[f] = -now;
    if (side(P[t[0]], P[t[1]], P[t[2]]) == 0)
      return false; // edge-on
    for (int e = 0; e < 3; ++e)
    {
      const int g = Adj[f][e];
      if (g >= 0 && stamp[g] == -now)
        continue;
      const int a = t[e], b = t[e == 2 ? 0 : e + 1], c = t[e == 0 ? 2 : e - 1];
      if (!apart.mayMeet(P[a], P[b]))
        continue;
      if (g < 0)
        return false; // a boundary over q
      const auto& tg = T[g];
      int k = 0;
      while (k < 2 && (tg[k] == a || tg[k] == b))
        ++k;
      const int s1 = side(P[a], P[b], P[c]), s2 = side(P[a], P[b], P[tg[k]]);
      if (s1 == 0 || s2 == 0 || s1 == s2)
        return false; // a fold seen along n, or too close to one to tell
      if (stamp[g] != now && stamp[g] != -now)
      {
        if (static_cast<int>(patch.size()) >= maxPatch)
          return false;
        stamp[g] = now;
        patch.push_back(g);
      }
    }
  }
  return true;
}

// ---- wedge bound of a fan (ebrRemesher's two directed bounds)
// A fan triangle (v, A, B) of a wedge bound, and the id its distance function is called with.
struct FanTri
{
  Vec3 A, B;
  int Id;
};
constexpr int MaxFan = 16;

// Upper bound of the distance from the triangle q to the fan `tris` around v (at most MaxFan
// triangles), from wedges around the axis (v, n) (ebrGeometry.h: fanWedges, fillFanGaps,
// wedgeBound), each bounded by dist(id, x); Inf where the fan gives no partition. `used` gets the
// ids the bound rests on (nused of them, at most 4 MaxFan): those of the wedges that meet q.
template <class F>
double fanBound(const Vec3 q[3], const Vec3& v, const Vec3& n, const FanTri* tris, int nt, F&& dist,
  double stop, int* used, int& nused)
{
  nused = 0;
  if (nt > MaxFan)
    return Inf;
  Vec3 ring[MaxFan];
  int pair[MaxFan][2], nr = 0;
  for (int t = 0; t < nt; ++t)
    for (int u = 0; u < 2; ++u)
    {
      const Vec3& x = u == 0 ? tris[t].A : tris[t].B;
      int r = -1;
      for (int k = 0; k < nr && r < 0; ++k)
        if (ring[k] == x)
          r = k;
      if (r < 0)
      {
        if (nr == MaxFan)
          return Inf;
        ring[nr] = x;
        r = nr++;
      }
      pair[t][u] = r;
    }
  Vec3 rays[4 * MaxFan];
  int first[2 * MaxFan], second[2 * MaxFan], cand[4 * MaxFan];
  const int nw = fanWedges(v, n, ring, nr, rays, first, second);
  if (nw == 0)
    return Inf;
  // each wedge between the two rays of a fan triangle is bounded by that triangle; a gap (a
  // boundary, or a fan triangle that is not a candidate) by its neighbours'
  bool any = false;
  for (int s = 0; s < nw; ++s)
  {
    cand[s] = -1;
    for (int t = 0; t < nt; ++t)
      if ((pair[t][0] == first[s] && pair[t][1] == second[s]) ||
        (pair[t][0] == second[s] && pair[t][1] == first[s]))
        cand[s] = tris[t].Id;
    any = any || cand[s] >= 0;
  }
  const int nb = any ? fillFanGaps(v, n, rays, cand, nw) : 0;
  if (nb == 0)
    return Inf;
  bool meets[4 * MaxFan];
  const double b = wedgeBound(
    q, v, n, rays, nb, [&](int s, const Vec3& x) { return dist(cand[s], x); }, stop, meets);
  if (!(b <= stop))
    return b; // (stopped early: not a bound to keep, and its wedges are not all known)
  for (int s = 0; s < nb; ++s)
    if (meets[s] && std::find(used, used + nused, cand[s]) == used + nused)
      used[nused++] = cand[s];
  return nused > 0 ? b : Inf;
}
} // namespace ebr

#endif
