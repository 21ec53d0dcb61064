// SPDX-License-Identifier: BSD-3-Clause
//
// Error-bounded minimal-angle remeshing, VTK-free core. Overview of the phases (see ebrRemesher.h):
//  1. setUp():            half-edge copy of the input; every input face is its own witness.
//  2. simplify():         fidelity-only edge collapses, shortest edge first (authors' initial pass).
//  3. anglePass():        the dynamic priority queue of small angles (paper, section 2), resolved by
//                         collapse, flip, relocation, or a longest-side-propagation split.
//  4. finishingPasses(): coarsening (collapses that keep every angle above theta, shortest edge
//                         first), finalRelocation() (every vertex, smallest incident angle first,
//                         the authors' final pass), coarsening once more, a relocation of what it
//                         changed.
//  5. extract():          compact output, seam copies glued back, per-face angle and error.
//
// Every operator is a query/act pair: a Proposal lists the faces it removes or changes and the
// triangles that replace them; evaluate*() checks geometry (no flipped or degenerate face), quality
// and fidelity (certified, both directions) without touching the mesh; commit() applies the
// bookkeeping after the topological operator ran.
#include "ebrRemesher.h"

#include "ebrDriver.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <system_error>
#include <mutex>
#include <thread>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <unordered_map>
#include <sstream>

namespace ebr
{
void BruteForceQuery::closest(const Vec3& p, int& triangle, double& dist2) const
{
  triangle = Invalid;
  dist2 = std::numeric_limits<double>::infinity();
  Vec3 q;
  for (size_t i = 0; i < Tris.size(); ++i)
  {
    const auto& t = Tris[i];
    double d = closestOnTriangle(p, Points[t[0]], Points[t[1]], Points[t[2]], q);
    if (d < dist2)
    {
      dist2 = d;
      triangle = static_cast<int>(i);
    }
  }
}



Result remesh(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& tris,
  const ClosestPointQuery& query, const Options& options)
{
  Result res;
  for (const auto& t : tris)
    for (int v : t)
      if (v < 0 || v >= static_cast<int>(points.size()))
      {
        res.message = "a triangle indexes a point that does not exist";
        return res;
      }
  // Non-finite coordinates would poison every distance and the crossing grid's cell indices.
  for (const auto& t : tris)
    for (int v : t)
      if (!points[v].allFinite())
      {
        res.message = "a triangle uses a point with a NaN or infinite coordinate";
        return res;
      }
  // Angles and distances multiply up to four lengths: outside this range of sizes they overflow or
  // underflow in double precision and the reported angles and bounds would be wrong.
  if (!tris.empty())
  {
    Vec3 lo = points[tris[0][0]], hi = lo;
    for (const auto& t : tris)
      for (int v : t)
      {
        lo = lo.cwiseMin(points[v]);
        hi = hi.cwiseMax(points[v]);
      }
    const double diagonal = (hi - lo).norm();
    if (std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()) > MaxCoordinate ||
      diagonal < MinDiagonal)
    {
      std::ostringstream m;
      m << "the surface's size is out of range: coordinates must lie within +-" << MaxCoordinate
        << " and the bounding-box diagonal (here " << diagonal << ") be at least " << MinDiagonal
        << "; scale the input";
      res.message = m.str();
      return res;
    }
  }
  if (tris.empty())
  {
    res.ok = true;
    res.stats.reachedMinAngle = true;
    return res;
  }
  // An input whose every angle is already at least theta needs no change: the angle pass finds no
  // work, and the simplification and final relocation, which would change the whole surface, are
  // skipped, so the output is the input (validated, consistently oriented, unused points left out).
  // Not for theta = 0, which every mesh meets: there the phases run as the options ask.
  Options opt = options;
  bool perfect = opt.minAngle > 0;
  for (size_t i = 0; perfect && i < tris.size(); ++i)
    perfect = minAngle(points[tris[i][0]], points[tris[i][1]], points[tris[i][2]]) >= opt.minAngle;
  if (perfect)
  {
    opt.initialSimplification = false;
    opt.coarsening = false;
    opt.finalRelocation = false;
  }
  detail::Remesher r(points, tris, query, opt, res);
  res.ok = r.run();
  return res;
}
} // namespace ebr
