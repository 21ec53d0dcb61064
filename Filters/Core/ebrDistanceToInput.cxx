// SPDX-License-Identifier: BSD-3-Clause
//
// Distances from points of the remesh to the input: a descent over input faces from a hint, the
// exact query where that decides, and the projection of the optimisation targets.
#include "ebrDriver.h"


namespace ebr
{
namespace detail
{
InputDistance Remesher::queryNear(const Vec3& x, int hint, int hint2, int hint3, bool exactIfFar, int lane) const
{
  std::vector<int>& nearIds = BoundScratch[lane].NearIds;
  InputDistance r;
  r.F = Invalid;
  r.D = Inf;
  int feat = Inside;
  auto eval = [&](int g, int& ft) {
    return std::sqrt(InTri[g].closest(x, nullptr, &ft));
  };
  for (int h : { hint, hint2, hint3 })
    if (h != Invalid && h != r.F)
    {
      int ft;
      double d = eval(h, ft);
      if (d < r.D)
      {
        r.D = d;
        r.F = h;
        feat = ft;
      }
    }
  if (r.F == Invalid)
    return queryPoint(x);
  // Descent to a local minimum of the distance over the input: from the current face, move to the
  // neighbour across the edge, or around the corner, where the closest point sits, while that is
  // strictly closer. Each step looks at one to a handful of faces.
  for (int step = 0; step < 256 && feat != Inside; ++step)
  {
    int best = r.F, bestFeat = feat;
    double bd = r.D;
    auto consider = [&](int g) {
      if (g == Invalid || g == r.F)
        return;
      int ft;
      double d = eval(g, ft);
      if (d < bd || (d == bd && g < best))
      {
        bd = d;
        best = g;
        bestFeat = ft;
      }
    };
    if (feat >= OnAB)
      consider(InAdj[r.F][feat - OnAB]);
    else
    {
      const int v = InputTris[r.F][feat - AtA];
      for (int i = InVFStart[v]; i < InVFStart[v + 1]; ++i)
        consider(InVF[i]);
    }
    if (best == r.F || !(bd < r.D))
      break;
    r.F = best;
    r.D = bd;
    feat = bestFeat;
  }
  if (r.D > Delta && exactIfFar)
  {
    // would be a rejection: let the exact query decide whether a closer face was missed
    auto lock = lockQuery();
    if (Query.trianglesNear(x, Delta, nearIds))
    {
      lock = std::unique_lock<std::mutex>(); // (nearIds is this thread's)
      // (the locator's candidates, measured with the kernel every other distance here uses)
      for (int g : nearIds)
        if (g >= 0 && g < static_cast<int>(InTri.size()))
        {
          const double reach = std::min(r.D, Delta) + InRadius[g];
          if ((x - InCenter[g]).squaredNorm() > reach * reach)
            continue; // (its bounding sphere is farther than the best so far)
          int ft;
          const double d = eval(g, ft);
          // (ties to the smaller id: the locator's order of candidates depends on its bins)
          if (d < r.D || (d == r.D && g < r.F))
          {
            r.D = d;
            r.F = g;
          }
        }
      return r;
    }
    int f;
    double d2;
    if (Query.closestWithin(x, Delta, f, d2) && f != Invalid && std::sqrt(d2) < r.D)
    {
      r.F = f;
      r.D = std::sqrt(d2);
    }
  }
  return r;
}

// Projection for the optimisation targets: a good local answer is all they need (whatever comes of it
// is certified afterwards), so no exact query.
Vec3 Remesher::projectToInput(const Vec3& x, int hint, int hint2, int hint3, int* found) const
{
  InputDistance i = queryNear(x, hint, hint2, hint3, false);
  if (found)
    *found = i.F;
  if (i.F == Invalid)
    return x;
  const auto& t = InputTris[i.F];
  Vec3 q;
  closestOnTriangle(x, InputPoints[t[0]], InputPoints[t[1]], InputPoints[t[2]], q);
  return q;
}
} // namespace detail
} // namespace ebr
