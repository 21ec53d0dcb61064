// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrGeometry.h
 * @brief Small exact-enough geometric kernels of the remesher: point-triangle distance, angles,
 *        orientation. The intersection predicates are in ebrIntersection.h, the geometry of the
 *        certified bounds in ebrBoundGeometry.h.
 */
#ifndef ebrGeometry_h
#define ebrGeometry_h

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "ebrMesh.h"

namespace ebr
{
constexpr double Pi = 3.14159265358979323846;
constexpr double RadToDeg = 180.0 / Pi;
constexpr double Inf = std::numeric_limits<double>::infinity();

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

/// The edge (q[e], q[e + 1 mod 3]) of a triangle that is longest (the first of equal ones), and its
/// squared length: where the bounds' refinement bisects a piece.
inline int longestEdge(const Vec3 q[3], double& length2)
{
  int e = 0;
  length2 = -1;
  for (int k = 0; k < 3; ++k)
  {
    const double l = (q[(k + 1) % 3] - q[k]).squaredNorm();
    if (l > length2)
    {
      length2 = l;
      e = k;
    }
  }
  return e;
}

/// Circumradius bound of the farthest point of a triangle from its nearest corner: longest edge / sqrt(3).
inline double coverRadius(const Vec3& a, const Vec3& b, const Vec3& c)
{
  double l = std::max({ (a - b).squaredNorm(), (b - c).squaredNorm(), (c - a).squaredNorm() });
  return std::sqrt(l / 3.0);
}
} // namespace ebr

#endif
