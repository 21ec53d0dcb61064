// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrGeometry.h
 * @brief Small exact-enough geometric kernels of the remesher: point-triangle distance, angles.
 */
#ifndef ebrGeometry_h
#define ebrGeometry_h

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "ebrMesh.h"

namespace ebr
{
constexpr double Pi = 3.14159265358979323846;
constexpr double RadToDeg = 180.0 / Pi;

/// Closest point to p on segment [a, b].
inline Vec3 closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  Vec3 ab = b - a;
  double l2 = ab.squaredNorm();
  if (l2 <= 0.0)
    return a;
  double t = std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
  return a + t * ab;
}

/**
 * Closest point to p on triangle (a, b, c), by Voronoi regions of the vertices and edges; a degenerate
 * (collinear) triangle is treated as the union of its edges. Returns the squared distance; `out` gets
 * the closest point.
 */
/// Where the closest point lies: inside, at a corner (a, b, c) or on an edge (ab, bc, ca).
enum Feature : int
{
  Inside = 0,
  AtA = 1,
  AtB = 2,
  AtC = 3,
  OnAB = 4,
  OnBC = 5,
  OnCA = 6
};

inline double closestOnTriangle(
  const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Vec3& out, int* feature = nullptr)
{
  int dummy;
  int& ft = feature ? *feature : dummy;
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const Vec3 n = ab.cross(ac);
  const double n2 = n.squaredNorm();
  const double scale = std::max(ab.squaredNorm(), ac.squaredNorm());
  if (!(n2 > 1e-24 * scale * scale))
  {
    // collinear or tiny: closest of the three edges
    Vec3 q1 = closestOnSegment(p, a, b), q2 = closestOnSegment(p, b, c), q3 = closestOnSegment(p, c, a);
    double d1 = (p - q1).squaredNorm(), d2 = (p - q2).squaredNorm(), d3 = (p - q3).squaredNorm();
    if (d1 <= d2 && d1 <= d3)
    {
      ft = OnAB;
      out = q1;
      return d1;
    }
    if (d2 <= d3)
    {
      ft = OnBC;
      out = q2;
      return d2;
    }
    ft = OnCA;
    out = q3;
    return d3;
  }
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
  {
    ft = AtA;
    out = a;
    return ap.squaredNorm();
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
  {
    ft = AtB;
    out = b;
    return bp.squaredNorm();
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    ft = OnAB;
    out = a + (d1 / (d1 - d3)) * ab;
    return (p - out).squaredNorm();
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
  {
    ft = AtC;
    out = c;
    return cp.squaredNorm();
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    ft = OnCA;
    out = a + (d2 / (d2 - d6)) * ac;
    return (p - out).squaredNorm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    ft = OnBC;
    out = b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    return (p - out).squaredNorm();
  }
  // inside: distance to the plane. dist * (dist / n2), not dist * dist / n2: dist grows like the cube
  // of the size, so its square underflowed to 0 (a distance of 0 for points off the plane) for
  // triangles smaller than about 1e-51.
  ft = Inside;
  const double dist = n.dot(ap);
  out = p - (dist / n2) * n;
  return dist * (dist / n2);
}

/**
 * A triangle prepared for many closest-point queries: the edge vectors and their dot products are
 * computed once, so a query costs two dot products plus the Voronoi-region tests of
 * closestOnTriangle() (same regions, same features). Degenerate triangles fall back to it.
 */
struct PreparedTriangle
{
  Vec3 A, B, C, AB, AC, N;
  double D00 = 0, D01 = 0, D11 = 0, N2 = 0;
  bool Degenerate = true;
  PreparedTriangle() = default;
  PreparedTriangle(const Vec3& a, const Vec3& b, const Vec3& c)
    : A(a)
    , B(b)
    , C(c)
    , AB(b - a)
    , AC(c - a)
  {
    N = AB.cross(AC);
    N2 = N.squaredNorm();
    D00 = AB.squaredNorm();
    D01 = AB.dot(AC);
    D11 = AC.squaredNorm();
    const double scale = std::max(D00, D11);
    Degenerate = !(N2 > 1e-24 * scale * scale);
  }
  /// Squared distance from p; `out` (if given) gets the closest point, `feature` where it lies.
  double closest(const Vec3& p, Vec3* out = nullptr, int* feature = nullptr) const
  {
    int dummy;
    int& ft = feature ? *feature : dummy;
    if (Degenerate)
    {
      Vec3 q;
      const double d = closestOnTriangle(p, A, B, C, q, &ft);
      if (out)
        *out = q;
      return d;
    }
    const Vec3 ap = p - A;
    const double d1 = AB.dot(ap), d2 = AC.dot(ap);
    Vec3 q;
    if (d1 <= 0 && d2 <= 0)
    {
      ft = AtA;
      q = A;
    }
    else
    {
      const double d3 = d1 - D00, d4 = d2 - D01, d5 = d1 - D01, d6 = d2 - D11;
      const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
      if (d3 >= 0 && d4 <= d3)
      {
        ft = AtB;
        q = B;
      }
      else if (vc <= 0 && d1 >= 0 && d3 <= 0)
      {
        ft = OnAB;
        q = A + (d1 / (d1 - d3)) * AB;
      }
      else if (d6 >= 0 && d5 <= d6)
      {
        ft = AtC;
        q = C;
      }
      else if (vb <= 0 && d2 >= 0 && d6 <= 0)
      {
        ft = OnCA;
        q = A + (d2 / (d2 - d6)) * AC;
      }
      else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
      {
        ft = OnBC;
        q = B + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (C - B);
      }
      else
      {
        ft = Inside;
        const double dist = N.dot(ap);
        if (out)
          *out = p - (dist / N2) * N;
        return dist * (dist / N2); // (not dist * dist / N2: see closestOnTriangle)
      }
    }
    if (out)
      *out = q;
    return (p - q).squaredNorm();
  }
};

inline double distanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  Vec3 q;
  return std::sqrt(closestOnTriangle(p, a, b, c, q));
}

/// Interior angle at a of triangle (a, b, c), in degrees; 0 for a degenerate corner.
inline double angleAt(const Vec3& a, const Vec3& b, const Vec3& c)
{
  Vec3 u = b - a, v = c - a;
  double s = u.cross(v).norm(), co = u.dot(v);
  if (s == 0.0 && co == 0.0)
    return 0.0;
  return std::atan2(s, co) * RadToDeg;
}

/// Smallest interior angle of the triangle, in degrees (0 when degenerate).
inline double minAngle(const Vec3& a, const Vec3& b, const Vec3& c)
{
  double a0 = angleAt(a, b, c), a1 = angleAt(b, c, a);
  double a2 = 180.0 - a0 - a1;
  if (a0 == 0.0 || a1 == 0.0)
    return 0.0;
  return std::max(0.0, std::min({ a0, a1, a2 }));
}

/// Signed volume (times 6) of the tetrahedron (a, b, c, d).
inline double orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return (b - a).cross(c - a).dot(d - a);
}

/// The ends of a segment, at signed plane distances (orient3d) dp and dq, lie strictly on both sides
/// of the plane, by more than eps.
inline bool endsAcrossPlane(double dp, double dq, double eps)
{
  return (dp > eps && dq < -eps) || (dp < -eps && dq > eps);
}

/// For a segment [p, q] across the plane of (a, b, c): it meets the plane inside the triangle or
/// within eps of one of its edges.
inline bool passesWithinEdges(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, double eps)
{
  const double s0 = orient3d(p, q, a, b), s1 = orient3d(p, q, b, c), s2 = orient3d(p, q, c, a);
  return (s0 >= -eps && s1 >= -eps && s2 >= -eps) || (s0 <= eps && s1 <= eps && s2 <= eps);
}

/// True if segment [p, q] crosses triangle (a, b, c): its ends strictly on both sides of the plane
/// (by more than eps: a segment that only touches the plane, or lies in it, is not a crossing), and
/// the point where it crosses the plane inside the triangle or within eps of one of its edges.
/// That margin is on the safe side on purpose: a segment that passes through a surface next to an
/// edge of it, within eps, crosses one of the edge's two faces, and a test strict at the edges
/// would report neither (the fuzzer found a relocation that pushed a face through a nearly coplanar
/// sheet that way, 1e-12 of the faces' size from an edge of the sheet).
inline bool segmentCrossesTriangle(
  const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, double eps)
{
  return endsAcrossPlane(orient3d(a, b, c, p), orient3d(a, b, c, q), eps) &&
    passesWithinEdges(p, q, a, b, c, eps);
}

/// True if two triangles cross: an edge of one passes through the other (segmentCrossesTriangle(),
/// next to its edges included). Pairs that lie in one plane, or touch it only at an end of an edge,
/// are not reported.
inline bool trianglesCross(const Vec3 t[3], const Vec3 u[3], double eps)
{
  // The corners' sides of the other plane, each computed once (segmentCrossesTriangle()'s first two
  // orientations, the same expressions): most pairs have no edge across the other's plane at all.
  double dt[3], du[3];
  for (int k = 0; k < 3; ++k)
  {
    dt[k] = orient3d(u[0], u[1], u[2], t[k]);
    du[k] = orient3d(t[0], t[1], t[2], u[k]);
  }
  for (int k = 0; k < 3; ++k)
  {
    const int l = (k + 1) % 3;
    if (endsAcrossPlane(dt[k], dt[l], eps) && passesWithinEdges(t[k], t[l], u[0], u[1], u[2], eps))
      return true;
    if (endsAcrossPlane(du[k], du[l], eps) && passesWithinEdges(u[k], u[l], t[0], t[1], t[2], eps))
      return true;
  }
  return false;
}

/// Distance between the segments [p, q] and [a, b] (either may be a point).
inline double segmentSegmentDistance(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b)
{
  const Vec3 d1 = q - p, d2 = b - a, r = p - a;
  const double A = d1.squaredNorm(), E = d2.squaredNorm(), F = d2.dot(r);
  double s = 0, t = 0;
  if (!(A > 0) && !(E > 0))
    return r.norm();
  if (!(A > 0))
    t = std::clamp(F / E, 0.0, 1.0);
  else
  {
    const double C = d1.dot(r);
    if (!(E > 0))
      s = std::clamp(-C / A, 0.0, 1.0);
    else
    {
      // the closest points of the two lines, then clamped to the segments (a parallel pair takes
      // s = 0 first; the clamping of t then finds the pair's closest points all the same)
      const double B = d1.dot(d2), den = A * E - B * B;
      s = den > 0 ? std::clamp((B * F - C * E) / den, 0.0, 1.0) : 0.0;
      t = (B * s + F) / E;
      if (t < 0)
      {
        t = 0;
        s = std::clamp(-C / A, 0.0, 1.0);
      }
      else if (t > 1)
      {
        t = 1;
        s = std::clamp((B - C) / A, 0.0, 1.0);
      }
    }
  }
  return ((p + s * d1) - (a + t * d2)).norm();
}

/// True if the segment [p, q] comes within tol of the triangle (a, b, c): it crosses it, touches it
/// or passes closer than tol (a degenerate triangle counts as met where the segment reaches its
/// line). Both ends farther than tol on one side of the plane: false at once.
inline bool segmentNearTriangle(
  const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, double tol)
{
  const Vec3 n = (b - a).cross(c - a);
  const double dp = n.dot(p - a), dq = n.dot(q - a), lim = tol * tol * n.squaredNorm();
  if ((dp > 0 && dq > 0 && dp * dp > lim && dq * dq > lim) ||
    (dp < 0 && dq < 0 && dp * dp > lim && dq * dq > lim))
    return false;
  // Separating axes (the segment's direction across each edge, and each edge's normal in the
  // plane): a gap wider than tol along a unit axis is a lower bound of the distance. (Projections
  // relative to a, so that their rounding is that of the faces' size.)
  {
    const Vec3 d = q - p, e[3] = { b - a, c - b, a - c };
    const Vec3 rp = p - a, rq = q - a, rb = b - a, rc = c - a;
    for (int k = 0; k < 6; ++k)
    {
      const Vec3 ax = k < 3 ? Vec3(d.cross(e[k])) : Vec3(n.cross(e[k - 3]));
      const double l2 = ax.squaredNorm();
      if (!(l2 > 0))
        continue;
      const double s0 = ax.dot(rp), s1 = ax.dot(rq), t1 = ax.dot(rb), t2 = ax.dot(rc);
      const double gap = std::max(std::min({ 0.0, t1, t2 }) - std::max(s0, s1),
        std::min(s0, s1) - std::max({ 0.0, t1, t2 }));
      if (gap > 0 && gap * gap > tol * tol * l2)
        return false;
    }
  }
  if ((dp > 0 && dq < 0) || (dp < 0 && dq > 0))
  {
    const Vec3 x = p + (dp / (dp - dq)) * (q - p);
    if ((b - a).cross(x - a).dot(n) >= 0 && (c - b).cross(x - b).dot(n) >= 0 &&
      (a - c).cross(x - c).dot(n) >= 0)
      return true;
  }
  return distanceToTriangle(p, a, b, c) <= tol || distanceToTriangle(q, a, b, c) <= tol ||
    segmentSegmentDistance(p, q, a, b) <= tol || segmentSegmentDistance(p, q, b, c) <= tol ||
    segmentSegmentDistance(p, q, c, a) <= tol;
}

/// True if triangles t and u meet anywhere but at the corners they share: they cross
/// (trianglesCross(), with its margin eps), touch, overlap in one plane or come closer than tol.
/// `sharedIds`: how many corners the caller knows to be one mesh vertex (or copies of one); -1
/// takes corners at the same position as shared. Corners at the same position beyond those touch:
/// true. Two shared corners (neighbours across an edge) are left to the fold-over test: false.
/// With one shared corner s they meet elsewhere exactly where the edge of one opposite s comes to
/// the other (their intersection is convex and holds s; its far end lies on such an edge). With
/// none, the edges' distances are computed only where they can be below tol: where a corner of one
/// lies within tol (or eps) of the other's plane, or where each has an edge across the other's
/// plane (two skew edges passing close).
inline bool trianglesMeet(const Vec3 t[3], const Vec3 u[3], double eps, double tol, int sharedIds = -1)
{
  int shared = 0, st = 0, su = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (t[i] == u[j])
      {
        ++shared;
        st = i;
        su = j;
      }
  if (sharedIds >= 0 && shared > sharedIds)
    return true; // (a corner on a corner of the other that is not the same vertex)
  if (shared >= 2)
    return false;
  if (shared == 1)
  {
    const Vec3 &t1 = t[(st + 1) % 3], &t2 = t[(st + 2) % 3], &u1 = u[(su + 1) % 3], &u2 = u[(su + 2) % 3];
    return segmentCrossesTriangle(t1, t2, u[0], u[1], u[2], eps) ||
      segmentCrossesTriangle(u1, u2, t[0], t[1], t[2], eps) ||
      segmentNearTriangle(t1, t2, u[0], u[1], u[2], tol) ||
      segmentNearTriangle(u1, u2, t[0], t[1], t[2], tol);
  }
  if (trianglesCross(t, u, eps))
    return true;
  const Vec3 nt = (t[1] - t[0]).cross(t[2] - t[0]), nu = (u[1] - u[0]).cross(u[2] - u[0]);
  const double lt = std::max(tol * tol * nt.squaredNorm(), eps * eps),
               lu = std::max(tol * tol * nu.squaredNorm(), eps * eps);
  bool onPlane = false, tAcross = false, uAcross = false;
  double a[3], b[3];
  for (int k = 0; k < 3; ++k)
  {
    a[k] = nu.dot(t[k] - u[0]); // (t's corners against u's plane)
    b[k] = nt.dot(u[k] - t[0]);
    onPlane = onPlane || a[k] * a[k] <= lu || b[k] * b[k] <= lt;
  }
  for (int k = 0; k < 3; ++k)
  {
    const int l = (k + 1) % 3;
    tAcross = tAcross || (a[k] > 0 && a[l] < 0) || (a[k] < 0 && a[l] > 0);
    uAcross = uAcross || (b[k] > 0 && b[l] < 0) || (b[k] < 0 && b[l] > 0);
  }
  if (!onPlane && !(tAcross && uAcross))
    return false;
  for (int k = 0; k < 3; ++k)
    if (segmentNearTriangle(t[k], t[(k + 1) % 3], u[0], u[1], u[2], tol) ||
      segmentNearTriangle(u[k], u[(k + 1) % 3], t[0], t[1], t[2], tol))
      return true;
  return false;
}

/// The contact tolerance of trianglesMeet() for a triangle: 1e-9 of its longest edge, plus 45
/// roundings of its largest coordinate (points placed on another face by a projection lie that
/// close to its plane, on either side).
inline double contactTolerance(const Vec3 t[3])
{
  const double l2 = std::max({ (t[1] - t[0]).squaredNorm(), (t[2] - t[1]).squaredNorm(), (t[0] - t[2]).squaredNorm() });
  const double c = std::max({ t[0].cwiseAbs().maxCoeff(), t[1].cwiseAbs().maxCoeff(), t[2].cwiseAbs().maxCoeff() });
  return 1e-9 * std::sqrt(l2) + 1e-14 * c;
}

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

/// Circumradius bound of the farthest point of a triangle from its nearest corner: longest edge / sqrt(3).
inline double coverRadius(const Vec3& a, const Vec3& b, const Vec3& c)
{
  double l = std::max({ (a - b).squaredNorm(), (b - c).squaredNorm(), (c - a).squaredNorm() });
  return std::sqrt(l / 3.0);
}
} // namespace ebr

#endif
