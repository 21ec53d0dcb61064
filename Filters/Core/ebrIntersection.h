// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrIntersection.h
 * @brief Intersection predicates of the no-crossing constraint: segment and triangle crossings,
 *        contacts within a tolerance (trianglesMeet()).
 */
#ifndef ebrIntersection_h
#define ebrIntersection_h

#include "ebrGeometry.h"

namespace ebr
{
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
} // namespace ebr

#endif
