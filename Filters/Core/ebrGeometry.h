// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrGeometry.h
 * @brief Small exact-enough geometric kernels of the remesher: point-triangle distance, angles.
 */
#ifndef ebrGeometry_h
#define ebrGeometry_h

#include <algorithm>
#include <cmath>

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

/// True if segment [p, q] crosses the interior of triangle (a, b, c) properly: strictly on both
/// sides of its plane and strictly inside its three edges (touching and coplanar cases are false).
inline bool segmentCrossesTriangle(
  const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, double eps)
{
  const double dp = orient3d(a, b, c, p), dq = orient3d(a, b, c, q);
  if (!((dp > eps && dq < -eps) || (dp < -eps && dq > eps)))
    return false;
  const double s0 = orient3d(p, q, a, b), s1 = orient3d(p, q, b, c), s2 = orient3d(p, q, c, a);
  return (s0 > eps && s1 > eps && s2 > eps) || (s0 < -eps && s1 < -eps && s2 < -eps);
}

/// True if two triangles cross: an edge of one passes properly through the other. Pairs that only
/// touch, or lie in one plane, are not reported.
inline bool trianglesCross(const Vec3 t[3], const Vec3 u[3], double eps)
{
  for (int k = 0; k < 3; ++k)
    if (segmentCrossesTriangle(t[k], t[(k + 1) % 3], u[0], u[1], u[2], eps) ||
      segmentCrossesTriangle(u[k], u[(k + 1) % 3], t[0], t[1], t[2], eps))
      return true;
  return false;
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

/// Circumradius bound of the farthest point of a triangle from its nearest corner: longest edge / sqrt(3).
inline double coverRadius(const Vec3& a, const Vec3& b, const Vec3& c)
{
  double l = std::max({ (a - b).squaredNorm(), (b - c).squaredNorm(), (c - a).squaredNorm() });
  return std::sqrt(l / 3.0);
}
} // namespace ebr

#endif
