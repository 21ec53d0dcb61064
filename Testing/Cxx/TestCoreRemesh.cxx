// SPDX-License-Identifier: BSD-3-Clause
// Tests of the remesher core (no VTK), with brute-force closest points. The guarantees are checked by
// code of this file that shares nothing with the remesher's bookkeeping: its own point-triangle
// distance (by projection and edge clamping) and dense barycentric sampling of both meshes.
#include "TestHarness.h"
#include "TestMeshes.h"

#include "ebrBoundGeometry.h"
#include "ebrGeometry.h"
#include "ebrIntersection.h"
#include "ebrMesh.h"
#include "ebrRemesher.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <cmath>

using namespace testmeshes;

namespace
{
// Independent point-triangle distance: projection onto the plane if inside, else the nearest of the
// three edges (each by clamped projection).
double segDist(const Vec3& p, const Vec3& a, const Vec3& b)
{
  Vec3 d = b - a;
  double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

double triDist(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  Vec3 n = (b - a).cross(c - a);
  double nn = n.squaredNorm();
  if (nn > 1e-30)
  {
    Vec3 q = p - ((p - a).dot(n) / nn) * n;
    // inside test with signed areas
    double s0 = (b - a).cross(q - a).dot(n), s1 = (c - b).cross(q - b).dot(n),
           s2 = (a - c).cross(q - c).dot(n);
    if (s0 >= 0 && s1 >= 0 && s2 >= 0)
      return (p - q).norm();
  }
  return std::min({ segDist(p, a, b), segDist(p, b, c), segDist(p, c, a) });
}

double distToMesh(const Vec3& p, const std::vector<Vec3>& P, const Tris& T)
{
  double d = 1e300;
  for (const auto& t : T)
    d = std::min(d, triDist(p, P[t[0]], P[t[1]], P[t[2]]));
  return d;
}

// max over dense samples of A of the distance to B
double sampledOneSided(const std::vector<Vec3>& PA, const Tris& TA, const std::vector<Vec3>& PB,
  const Tris& TB, int n)
{
  double worst = 0;
  for (const auto& t : TA)
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
      {
        double u = double(i) / n, v = double(j) / n;
        Vec3 x = (1 - u - v) * PA[t[0]] + u * PA[t[1]] + v * PA[t[2]];
        worst = std::max(worst, distToMesh(x, PB, TB));
      }
  return worst;
}

double angleDeg(const Vec3& a, const Vec3& b, const Vec3& c)
{
  Vec3 u = (b - a).normalized(), v = (c - a).normalized();
  return std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
}

double minAngleOf(const std::vector<Vec3>& P, const Tris& T)
{
  double m = 180;
  for (const auto& t : T)
    m = std::min({ m, angleDeg(P[t[0]], P[t[1]], P[t[2]]), angleDeg(P[t[1]], P[t[2]], P[t[0]]),
      angleDeg(P[t[2]], P[t[0]], P[t[1]]) });
  return m;
}

double diagonal(const std::vector<Vec3>& P)
{
  Vec3 lo = P[0], hi = P[0];
  for (const auto& p : P)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

struct Checked
{
  ebr::Result R;
  double delta;
};

// Runs the core and checks every guarantee independently; returns the result.
Checked runAndCheck(const Soup& in, double theta, double rel, bool expectAngle, int samples = 6,
  bool simplify = true, bool coarsen = true)
{
  ebr::BruteForceQuery q(in.P, in.T);
  ebr::Options opt;
  opt.initialSimplification = simplify;
  opt.coarsening = coarsen;
  opt.minAngle = theta;
  opt.maxError = rel * diagonal(in.P);
  Checked c{ ebr::remesh(in.P, in.T, q, opt), opt.maxError };
  const auto& r = c.R;
  CHECK_MSG(r.ok, r.message);
  if (!r.ok)
    return c;
  // output is a valid 2-manifold with the input's topology
  ebr::Mesh a, b;
  auto ra = a.fromTriangles(in.P, in.T);
  auto rb = b.fromTriangles(r.points, r.triangles);
  CHECK_MSG(rb.ok, rb.message);
  CHECK(b.validate().empty());
  CHECK(eulerCharacteristic(a) == eulerCharacteristic(b));
  CHECK(boundaryLoops(a) == boundaryLoops(b));
  CHECK((ra.seamEdges > 0) == (rb.seamEdges > 0)); // orientability kept
  CHECK(rb.reorientedFaces == 0 || ra.reorientedFaces > 0);
  // angles, measured here
  const double achieved = minAngleOf(r.points, r.triangles);
  CHECK(std::abs(achieved - r.stats.outputMinAngle) < 1e-6);
  if (expectAngle)
  {
    CHECK(r.stats.reachedMinAngle);
    CHECK_MSG(achieved >= theta - 1e-9, std::to_string(achieved));
  }
  // two-sided Hausdorff by dense sampling, both directions, against the bound
  const double d1 = sampledOneSided(r.points, r.triangles, in.P, in.T, samples);
  const double d2 = sampledOneSided(in.P, in.T, r.points, r.triangles, samples);
  CHECK_MSG(d1 <= c.delta * (1 + 1e-9), std::to_string(d1 / c.delta));
  CHECK_MSG(d2 <= c.delta * (1 + 1e-9), std::to_string(d2 / c.delta));
  // the certified value is an upper bound of what sampling sees, and within the bound
  CHECK(r.stats.maxError <= c.delta * (1 + 1e-12));
  // (less the rounding of this file's own distance, at the scale of the mesh)
  CHECK(r.stats.maxError >= std::max(d1, d2) * (1 - 1e-9) - 1e-14 * diagonal(in.P));
  // per-face arrays
  CHECK(r.faceMinAngle.size() == r.triangles.size() && r.faceError.size() == r.triangles.size());
  for (double e : r.faceError)
    CHECK(e <= c.delta * (1 + 1e-12));
  return c;
}
} // namespace

TEST_CASE(SphereWithPoleNeedles)
{
  Soup s = uvSphere(32, 9);
  CHECK(minAngleOf(s.P, s.T) < 15);
  auto c = runAndCheck(s, 30, 0.01, true);
  CHECK(c.R.stats.inputMinAngle < 15);
}

TEST_CASE(CoarseningRemovesVerticesAndKeepsTheGuarantees)
{
  // the angle pass's splits leave vertices that theta and delta do not need: the coarsening removes
  // some, and every guarantee still holds (checked independently by runAndCheck)
  Soup s = uvSphere(32, 16);
  for (size_t i = 0; i < s.P.size(); ++i)
    s.P[i] *= 1.0 + 0.01 * std::sin(17.0 * i);
  auto on = runAndCheck(s, 30, 0.003, true);
  auto off = runAndCheck(s, 30, 0.003, true, 6, true, false);
  CHECK(on.R.stats.coarseningCollapses > 0);
  CHECK(off.R.stats.coarseningCollapses == 0);
  CHECK_MSG(on.R.points.size() < off.R.points.size(),
    std::to_string(on.R.points.size()) + " vs " + std::to_string(off.R.points.size()));
  // it changes the whole surface, like the simplification: not without it
  auto local = runAndCheck(s, 30, 0.01, true, 6, false, true);
  CHECK(local.R.stats.coarseningCollapses == 0 && local.R.stats.simplifyCollapses == 0);
  // theta = 0: the coarsening keeps to the simplification's guard, no needles
  auto zero = runAndCheck(s, 0, 0.01, false);
  CHECK_MSG(zero.R.stats.outputMinAngle >= std::min(10.0, zero.R.stats.inputMinAngle) - 1e-9,
    std::to_string(zero.R.stats.outputMinAngle));
}

TEST_CASE(WithoutSimplificationOnlyBadRegionsChange)
{
  // A sphere with slivers around its poles and good, slightly jittered, triangles around its equator.
  // Without the simplification the surface may change only around the bad faces: every input vertex
  // more than three rings from a vertex of a face below theta comes back bit for bit, though the
  // final relocation is on (it could raise the jittered angles there too, and did before it kept to
  // the faces the angle pass changed: 84 of the 120 such vertices moved).
  Soup s = uvSphere(40, 20);
  for (size_t i = 1; i + 1 < s.P.size(); ++i)
    s.P[i] += 0.005 * Vec3(std::cos(3.0 * i), std::sin(5.0 * i), std::cos(7.0 * i));
  const double theta = 30;
  // rings around the bad faces, from the input's own connectivity
  std::vector<int> dist(s.P.size(), -1);
  std::vector<int> front;
  for (const auto& t : s.T)
  {
    const double a = std::min({ angleDeg(s.P[t[0]], s.P[t[1]], s.P[t[2]]),
      angleDeg(s.P[t[1]], s.P[t[2]], s.P[t[0]]), angleDeg(s.P[t[2]], s.P[t[0]], s.P[t[1]]) });
    if (a < theta)
      for (int v : t)
        if (dist[v] < 0)
        {
          dist[v] = 0;
          front.push_back(v);
        }
  }
  for (int k = 1; k <= 3; ++k)
  {
    std::vector<int> next;
    for (const auto& t : s.T)
      for (int i = 0; i < 3; ++i)
        if (dist[t[i]] == k - 1)
          for (int j = 1; j < 3; ++j)
          {
            const int u = t[(i + j) % 3];
            if (dist[u] < 0)
            {
              dist[u] = k;
              next.push_back(u);
            }
          }
    front = next;
  }
  std::vector<Vec3> far;
  for (size_t v = 0; v < s.P.size(); ++v)
    if (dist[v] < 0)
      far.push_back(s.P[v]);
  CHECK_MSG(far.size() >= 64, std::to_string(far.size())); // (a test with something to keep)
  auto c = runAndCheck(s, theta, 0.01, true, 4, false, true);
  CHECK(c.R.stats.simplifyCollapses == 0 && c.R.stats.coarseningCollapses == 0);
  CHECK(c.R.stats.finalRelocations > 0); // (the final relocation ran, near the poles)
  int kept = 0;
  for (const Vec3& x : far)
    kept += std::find(c.R.points.begin(), c.R.points.end(), x) != c.R.points.end() ? 1 : 0;
  CHECK_MSG(kept == static_cast<int>(far.size()), std::to_string(kept) + " of " + std::to_string(far.size()));
}

TEST_CASE(OpenHemisphereKeepsItsBoundary)
{
  Soup s = uvSphere(16, 10, false);
  runAndCheck(s, 30, 0.01, true);
}

TEST_CASE(HigherAngleOnIcosphere)
{
  Soup s = icosphere(2);
  // perturb deterministically so the mesh has bad angles
  for (size_t i = 0; i < s.P.size(); ++i)
    s.P[i] *= 1.0 + 0.01 * std::sin(17.0 * i);
  for (size_t i = 0; i < s.P.size(); i += 7)
    s.P[i] += 0.08 * Vec3(std::cos(3.0 * i), std::sin(5.0 * i), std::cos(7.0 * i));
  runAndCheck(s, 35, 0.02, false);
}

TEST_CASE(NonOrientableMoebius)
{
  Soup s = moebius(24);
  auto c = runAndCheck(s, 30, 0.01, false);
  CHECK(c.R.stats.seamEdges > 0);
}

TEST_CASE(Deterministic)
{
  Soup s = uvSphere(14, 8);
  ebr::BruteForceQuery q(s.P, s.T);
  ebr::Options opt;
  opt.maxError = 0.01 * diagonal(s.P);
  auto a = ebr::remesh(s.P, s.T, q, opt);
  auto b = ebr::remesh(s.P, s.T, q, opt);
  CHECK(a.ok && b.ok);
  CHECK(a.points.size() == b.points.size() && a.triangles == b.triangles);
  bool same = a.points.size() == b.points.size();
  for (size_t i = 0; same && i < a.points.size(); ++i)
    same = a.points[i] == b.points[i];
  CHECK(same);
}

// A query that counts how many threads are inside it at once: the core may call it from its helper
// threads, but never from two at a time (Options::threads). It answers trianglesNear() too (by brute
// force), as the filter's locator does, so that the core's path that releases its lock before it
// reads the candidates runs.
struct OneAtATimeQuery : ebr::ClosestPointQuery
{
  OneAtATimeQuery(const ebr::ClosestPointQuery& q, const Soup& s)
    : Q(q)
    , S(s)
    , Caller(std::this_thread::get_id())
  {
  }
  void closest(const Vec3& p, int& t, double& d2) const override
  {
    enter();
    Q.closest(p, t, d2);
    --Inside;
  }
  bool trianglesNear(const Vec3& p, double radius, std::vector<int>& ids) const override
  {
    enter();
    ++NearCalls;
    ids.clear();
    for (size_t i = 0; i < S.T.size(); ++i)
    {
      const auto& t = S.T[i];
      if (ebr::distanceToTriangle(p, S.P[t[0]], S.P[t[1]], S.P[t[2]]) <= radius)
        ids.push_back(static_cast<int>(i));
    }
    --Inside;
    return true;
  }
  // (remesh() calls prepare() once, beside its own set-up, before any query)
  void prepare() const override
  {
    Q.prepare();
    ++Prepares;
  }
  void enter() const
  {
    if (Prepares.load() == 0)
      Unprepared = true;
    if (++Inside != 1)
      Overlaps = true;
    ++Calls;
    if (std::this_thread::get_id() != Caller)
      ++FromHelpers;
  }
  const ebr::ClosestPointQuery& Q;
  const Soup& S;
  const std::thread::id Caller;
  mutable std::atomic<int> Inside{ 0 }, Calls{ 0 }, FromHelpers{ 0 }, NearCalls{ 0 }, Prepares{ 0 };
  mutable std::atomic<bool> Overlaps{ false }, Unprepared{ false };
};

TEST_CASE(ThreadsDoNotChangeTheResult)
{
  // every bound is computed alone, whichever thread runs it: the same output, certificates and
  // counts with 1, 2 and 3 threads (at most the machine's) and the automatic choice
  Soup s = uvSphere(32, 16);
  for (size_t i = 0; i < s.P.size(); ++i)
    s.P[i] *= 1.0 + 0.01 * std::sin(17.0 * i);
  ebr::BruteForceQuery bq(s.P, s.T);
  std::vector<ebr::Result> res;
  for (int threads : { 1, 2, 3, 0 })
  {
    OneAtATimeQuery q(bq, s);
    ebr::Options opt;
    opt.maxError = 0.003 * diagonal(s.P);
    opt.threads = threads;
    res.push_back(ebr::remesh(s.P, s.T, q, opt));
    const auto& r = res.back();
    CHECK_MSG(r.ok, r.message);
    CHECK(!q.Overlaps);
    CHECK(q.Prepares == 1 && !q.Unprepared);
    CHECK(q.Calls > 0 && q.NearCalls > 0);
    // (the helpers ran tasks: some of their bounds asked the query)
    if (threads == 1)
      CHECK(q.FromHelpers == 0);
    if (r.stats.threads > 1)
      CHECK_MSG(q.FromHelpers > 0, std::to_string(q.FromHelpers) + " of " + std::to_string(q.Calls));
    const int hardware = static_cast<int>(std::thread::hardware_concurrency());
    const int most = hardware > 0 ? hardware : ebr::MaxThreads;
    if (threads > 0)
      CHECK_MSG(r.stats.threads == std::min(threads, most), std::to_string(r.stats.threads));
    else
      CHECK(r.stats.threads >= 1 && r.stats.threads <= std::min(2, most));
  }
  const auto& a = res[0];
  CHECK(a.stats.simplifyCollapses > 0 && a.stats.splits + a.stats.collapses > 0);
  for (size_t k = 1; k < res.size(); ++k)
  {
    const auto& b = res[k];
    CHECK(a.points == b.points);
    CHECK(a.triangles == b.triangles);
    CHECK(a.faceError == b.faceError);
    CHECK(a.faceMinAngle == b.faceMinAngle);
    CHECK(a.stats.maxError == b.stats.maxError);
    CHECK(a.stats.simplifyCollapses == b.stats.simplifyCollapses && a.stats.collapses == b.stats.collapses &&
      a.stats.splits == b.stats.splits && a.stats.flips == b.stats.flips &&
      a.stats.relocations == b.stats.relocations && a.stats.iterations == b.stats.iterations &&
      a.stats.coarseningCollapses == b.stats.coarseningCollapses);
  }
}

TEST_CASE(PerfectMeshIsLeftAlone)
{
  // every angle of a regular octahedron is 60 degrees: nothing to do without simplification
  Soup s = octahedron();
  ebr::BruteForceQuery q(s.P, s.T);
  ebr::Options opt;
  opt.maxError = 0.01;
  opt.initialSimplification = false;
  auto r = ebr::remesh(s.P, s.T, q, opt);
  CHECK(r.ok);
  CHECK(r.points.size() == s.P.size());
  bool same = r.triangles.size() == s.T.size();
  for (size_t i = 0; same && i < r.points.size(); ++i)
    same = r.points[i] == s.P[i];
  for (size_t i = 0; same && i < s.T.size(); ++i)
    same = r.triangles[i] == s.T[i];
  CHECK(same);
  CHECK(r.stats.collapses + r.stats.splits + r.stats.flips + r.stats.relocations == 0);
}

TEST_CASE(PerfectMeshIsLeftAloneWhateverThePhases)
{
  // simplification and final relocation are on, but no angle is below theta: nothing may change
  Soup s = octahedron();
  ebr::BruteForceQuery q(s.P, s.T);
  ebr::Options opt;
  opt.maxError = 0.05;
  auto r = ebr::remesh(s.P, s.T, q, opt);
  CHECK(r.ok);
  CHECK(r.points == s.P);
  CHECK(r.triangles == s.T);
  CHECK(r.stats.simplifyCollapses + r.stats.finalRelocations == 0);
  // theta = 0, which every mesh meets, is no reason to skip the phases: they run as asked (the
  // simplification removes vertices); with both off, nothing changes
  Soup u = uvSphere(12, 8);
  ebr::BruteForceQuery qu(u.P, u.T);
  opt.minAngle = 0;
  opt.maxError = 0.01 * diagonal(u.P);
  r = ebr::remesh(u.P, u.T, qu, opt);
  CHECK(r.ok && r.stats.simplifyCollapses > 0);
  ebr::Options off = opt;
  off.initialSimplification = false;
  off.finalRelocation = false;
  r = ebr::remesh(u.P, u.T, qu, off);
  CHECK(r.ok);
  CHECK(r.points == u.P);
  CHECK(r.triangles == u.T);
  // the simplification alone off: the final relocation keeps to what the angle pass changed, nothing
  off.finalRelocation = true;
  r = ebr::remesh(u.P, u.T, qu, off);
  CHECK(r.ok);
  CHECK(r.points == u.P);
  CHECK(r.triangles == u.T);
  // one angle below theta: the phases run as asked (the simplification removes vertices)
  opt.minAngle = 30;
  r = ebr::remesh(u.P, u.T, qu, opt);
  CHECK(r.ok && r.stats.simplifyCollapses > 0);
}

TEST_CASE(WedgeBoundIsAnUpperBound)
{
  // Random fans around o (k outer vertices off the plane, some fan triangles missing: open fans
  // and gaps) and random pieces near o. The wedges of fanWedges() get the fan triangle between
  // their two rays, or a neighbouring one in a gap, as the remesher does. wedgeBound() must be at
  // least the distance to the present fan triangles that dense sampling of the piece sees, with
  // this file's own distance.
  unsigned s = 12345;
  auto rnd = [&]() {
    s = s * 1103515245u + 12345u;
    return ((s >> 8) & 0xFFFF) / 65535.0;
  };
  int accepted = 0, flat = 0, gaps = 0, extraRays = 0;
  for (int trial = 0; trial < 600; ++trial)
  {
    const int k = 2 + trial % 7;
    const Vec3 o(0.1 * (rnd() - 0.5), 0.1 * (rnd() - 0.5), 0.05 * (rnd() - 0.5));
    const bool planar = trial % 4 == 0;
    std::vector<Vec3> w(k);
    for (int i = 0; i < k; ++i)
    {
      const double a = 2 * 3.14159265358979323846 * (i + 0.8 * rnd()) / k;
      const double r = 0.5 + rnd();
      w[i] = Vec3(r * std::cos(a), r * std::sin(a), planar ? o[2] : 0.3 * (rnd() - 0.5));
    }
    // fan triangle i: (o, w[i], w[i + 1]); some missing, never all
    std::vector<bool> present(k, true);
    if (trial % 3 == 1)
      for (int i = 0; i < k; ++i)
        present[i] = rnd() < 0.6;
    present[trial % k] = true;
    if (k == 2)
    {
      present[0] = true; // two points: one triangle
      present[1] = false;
    }
    const Vec3 n(0, 0, 1);
    Vec3 q[3];
    for (auto& x : q)
      x = Vec3(0.8 * (rnd() - 0.5), 0.8 * (rnd() - 0.5), planar ? o[2] : 0.1 * (rnd() - 0.5));
    Vec3 rays[32];
    int first[32], second[32], cand[32];
    const int m = ebr::fanWedges(o, n, w.data(), k, rays, first, second);
    if (m == 0)
      continue;
    ++accepted;
    bool gap = false;
    for (int i = 0; i < m; ++i)
    {
      cand[i] = -1;
      for (int t = 0; t < k; ++t)
        if (present[t] && ((first[i] == t && second[i] == (t + 1) % k) ||
                            (second[i] == t && first[i] == (t + 1) % k)))
          cand[i] = t;
      gap = gap || cand[i] < 0;
    }
    gaps += gap;
    Vec3 rays2[64];
    int cand2[64];
    std::copy(rays, rays + m, rays2);
    std::copy(cand, cand + m, cand2);
    const int m2 = ebr::fillFanGaps(o, n, rays2, cand2, m);
    CHECK(m2 >= m);
    if (m2 == 0)
      continue;
    for (int i = 0; i < m2; ++i)
      CHECK(cand2[i] >= 0);
    auto triD = [&](int t, const Vec3& x) { return triDist(x, o, w[t], w[(t + 1) % k]); };
    const double b =
      ebr::wedgeBound(q, o, n, rays2, m2, [&](int i, const Vec3& x) { return triD(cand2[i], x); }, 1e300);
    // homogeneous in the coordinates: on a copy scaled by a power of two (exact), the rays, the
    // wedges and the bound are the same, scaled (an absolute length such as a unit offset from o
    // breaks that, and with it the remesher's scale invariance)
    for (int shift : { -20, 30 })
    {
      auto sc = [&](const Vec3& x) { return Vec3(std::ldexp(x[0], shift), std::ldexp(x[1], shift), std::ldexp(x[2], shift)); };
      std::vector<Vec3> ws(k);
      for (int i = 0; i < k; ++i)
        ws[i] = sc(w[i]);
      const Vec3 os = sc(o), qs[3] = { sc(q[0]), sc(q[1]), sc(q[2]) };
      Vec3 raysS[64];
      int firstS[32], secondS[32], candS[64];
      const int mS = ebr::fanWedges(os, n, ws.data(), k, raysS, firstS, secondS);
      CHECK(mS == m);
      std::copy(cand, cand + m, candS);
      const int m2S = mS == m ? ebr::fillFanGaps(os, n, raysS, candS, m) : -1;
      CHECK(m2S == m2);
      bool same = m2S == m2;
      for (int i = 0; i < m2 && same; ++i)
        same = raysS[i] == sc(rays2[i]) && candS[i] == cand2[i];
      CHECK_MSG(same, "rays of the fan scaled by 2^" + std::to_string(shift) + " are not the scaled rays");
      const double bS = ebr::wedgeBound(qs, os, n, raysS, m2,
        [&](int i, const Vec3& x) { return triDist(x, os, ws[cand2[i]], ws[(cand2[i] + 1) % k]); }, 1e300);
      CHECK_MSG(bS == std::ldexp(b, shift), "the bound scaled by 2^" + std::to_string(shift) + " is not the scaled bound");
    }
    extraRays += m > k || m2 > m;
    double seen = 0;
    const int ns = 40;
    for (int i = 0; i <= ns; ++i)
      for (int j = 0; i + j <= ns; ++j)
      {
        const double u = double(i) / ns, v = double(j) / ns;
        const Vec3 x = (1 - u - v) * q[0] + u * q[1] + v * q[2];
        double d = 1e300;
        for (int t = 0; t < k; ++t)
          if (present[t])
            d = std::min(d, triD(t, x));
        seen = std::max(seen, d);
      }
    CHECK_MSG(seen <= b + 1e-12, std::to_string(seen) + " > " + std::to_string(b));
    if (planar && !gap && k >= 3)
    {
      // a flat piece inside a flat convex fan is at distance 0: the bound must see that at once
      auto inFan = [&](const Vec3& x) {
        for (int t = 0; t < k; ++t)
        {
          const Vec3 &a = o, &b2 = w[t], &c2 = w[(t + 1) % k];
          const double d0 = (b2 - a).cross(x - a)[2], d1 = (c2 - b2).cross(x - b2)[2],
                       d2 = (a - c2).cross(x - c2)[2];
          if (d0 >= 0 && d1 >= 0 && d2 >= 0)
            return true;
        }
        return false;
      };
      bool inside = true; // (the piece is in the fan if its corners are and the fan is convex)
      for (int t = 0; t < k; ++t)
        inside = inside && (w[t] - w[(t + k - 1) % k]).cross(w[(t + 1) % k] - w[t])[2] > 0 &&
          (w[t] - o).cross(w[(t + 1) % k] - o)[2] > 0;
      for (const auto& x : q)
        inside = inside && inFan(x);
      if (inside)
      {
        ++flat;
        CHECK_MSG(b < 1e-12, std::to_string(b));
      }
    }
  }
  CHECK(accepted > 400);
  CHECK(gaps > 50);
  CHECK(extraRays > 50); // (the rays fanWedges and fillFanGaps add, whose placement the scaling checks)
  CHECK(flat > 5);
  // no partition: one point, a point on the axis, two points in one direction
  const Vec3 o(0, 0, 0), n(0, 0, 1);
  Vec3 rays[32];
  int first[32], second[32];
  const Vec3 one[1] = { Vec3(1, 0, 0) };
  CHECK(ebr::fanWedges(o, n, one, 1, rays, first, second) == 0);
  const Vec3 onAxis[3] = { Vec3(1, 0, 0), Vec3(0, 0, 2), Vec3(-1, -1, 0) };
  CHECK(ebr::fanWedges(o, n, onAxis, 3, rays, first, second) == 0);
  const Vec3 same[3] = { Vec3(1, 0, 0), Vec3(2, 0, 0.5), Vec3(-1, -1, 0) };
  CHECK(ebr::fanWedges(o, n, same, 3, rays, first, second) == 0);
  // a wedge of half a turn or more is split in two
  const Vec3 half[3] = { Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0.01, 0) };
  CHECK(ebr::fanWedges(o, n, half, 3, rays, first, second) == 4);
  const Vec3 good[3] = { Vec3(1, 0, 0), Vec3(-1, 1, 0), Vec3(-1, -1, 0) };
  CHECK(ebr::fanWedges(o, n, good, 3, rays, first, second) == 3);
}

TEST_CASE(PrismPartsCoverAPieceOverAHeightField)
{
  // A jittered 6 x 6 height field and random pieces (tilted, inside its footprint): the parts of a
  // piece over the grid's triangles (clipToPrism along the piece's normal, each bounded at its
  // corners by that triangle) must cover the piece, so their bound is at least the distance to the
  // grid that dense sampling sees, with this file's own distance. segmentMayMeetAlong must never
  // say "apart" for a segment that sampling sees inside the piece's projection.
  unsigned s = 777;
  auto rnd = [&]() {
    s = s * 1103515245u + 12345u;
    return ((s >> 8) & 0xFFFF) / 65535.0;
  };
  const int g = 6;
  std::vector<Vec3> P;
  for (int j = 0; j <= g; ++j)
    for (int i = 0; i <= g; ++i)
      P.emplace_back(i + 0.3 * (rnd() - 0.5) * (i > 0 && i < g), j + 0.3 * (rnd() - 0.5) * (j > 0 && j < g),
        0.4 * (rnd() - 0.5));
  std::vector<std::array<int, 3>> T;
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i)
    {
      const int a = j * (g + 1) + i, b = a + 1, c = a + g + 1, d = c + 1;
      T.push_back({ a, b, d });
      T.push_back({ a, d, c });
    }
  int covered = 0, meetsChecked = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    Vec3 q[3];
    for (auto& x : q)
      x = Vec3(1 + 4 * rnd(), 1 + 4 * rnd(), 0.3 * (rnd() - 0.5));
    const Vec3 n = (q[1] - q[0]).cross(q[2] - q[0]);
    if (n.norm() < 0.5 || std::abs(n[2]) < 0.5 * n.norm())
      continue;
    double b = 0;
    for (const auto& t : T)
    {
      Vec3 poly[16];
      const int np = ebr::clipToPrism(q, P[t[0]], P[t[1]], P[t[2]], n, poly);
      CHECK(np <= 6);
      for (int j = 0; j < np; ++j)
        b = std::max(b, triDist(poly[j], P[t[0]], P[t[1]], P[t[2]]));
    }
    double seen = 0;
    const int ns = 30;
    for (int i = 0; i <= ns; ++i)
      for (int j = 0; i + j <= ns; ++j)
      {
        const double u = double(i) / ns, v = double(j) / ns;
        const Vec3 x = (1 - u - v) * q[0] + u * q[1] + v * q[2];
        double d = 1e300;
        for (const auto& t : T)
          d = std::min(d, triDist(x, P[t[0]], P[t[1]], P[t[2]]));
        seen = std::max(seen, d);
      }
    CHECK_MSG(seen <= b + 1e-12, std::to_string(seen) + " > " + std::to_string(b));
    ++covered;
    // segments of the grid against the piece, seen along n
    const Vec3 nn = n.normalized();
    for (const auto& t : T)
      for (int e = 0; e < 3; ++e)
      {
        const Vec3 &e0 = P[t[e]], &e1 = P[t[(e + 1) % 3]];
        bool inside = false;
        for (int k = 0; k <= 40 && !inside; ++k)
        {
          const Vec3 x = e0 + (k / 40.0) * (e1 - e0);
          double sgn[3];
          for (int m = 0; m < 3; ++m)
            sgn[m] = (q[(m + 1) % 3] - q[m]).cross(x - q[m]).dot(nn);
          inside = (sgn[0] >= 0 && sgn[1] >= 0 && sgn[2] >= 0) || (sgn[0] <= 0 && sgn[1] <= 0 && sgn[2] <= 0);
        }
        if (inside)
        {
          ++meetsChecked;
          CHECK(ebr::segmentMayMeetAlong(e0, e1, q, n));
        }
      }
  }
  CHECK(covered > 150);
  CHECK(meetsChecked > 1000);
  // apart: a segment beside a triangle, and one crossing it
  const Vec3 q[3] = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0) }, up(0, 0, 1);
  CHECK(!ebr::segmentMayMeetAlong(Vec3(1, 1, 5), Vec3(2, 0.5, -5), q, up));
  CHECK(ebr::segmentMayMeetAlong(Vec3(-1, 0.2, 5), Vec3(2, 0.2, -5), q, up));
  // edge-on triangle: no part
  Vec3 poly[16];
  CHECK(ebr::clipToPrism(q, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 1), up, poly) == 0);
}

namespace
{
std::vector<std::array<int, 3>> adjacency(const std::vector<std::array<int, 3>>& T)
{
  std::vector<std::array<int, 3>> adj(T.size(), { -1, -1, -1 });
  for (size_t f = 0; f < T.size(); ++f)
    for (size_t g = 0; g < T.size(); ++g)
      for (int e = 0; e < 3 && g != f; ++e)
        for (int k = 0; k < 3; ++k)
        {
          const int a = T[f][e], b = T[f][(e + 1) % 3], c = T[g][k], d = T[g][(k + 1) % 3];
          if ((a == c && b == d) || (a == d && b == c))
            adj[f][e] = static_cast<int>(g);
        }
  return adj;
}

// The prism bound as the remesher computes it (prismPatch, then the parts), or -1 when it refuses.
double prismBoundOf(const Vec3 q[3], const std::vector<Vec3>& P, const std::vector<std::array<int, 3>>& T,
  const int* seeds, int ns)
{
  const Vec3 n = (q[1] - q[0]).cross(q[2] - q[0]);
  std::vector<int> patch, stamp(T.size(), 0);
  if (!ebr::prismPatch(q, n, P, T, adjacency(T), seeds, ns, 48, patch, stamp, 1))
    return -1;
  double b = 0;
  bool any = false;
  for (int f : patch)
  {
    Vec3 poly[16];
    const int np = ebr::clipToPrism(q, P[T[f][0]], P[T[f][1]], P[T[f][2]], n, poly);
    any = any || np > 0;
    for (int j = 0; j < np; ++j)
      b = std::max(b, triDist(poly[j], P[T[f][0]], P[T[f][1]], P[T[f][2]]));
  }
  return any ? b : -1;
}

// The same, grown from the faces closest to q's corners (by brute force), as the remesher seeds it.
double prismBoundFromClosest(const Vec3 q[3], const std::vector<Vec3>& P, const std::vector<std::array<int, 3>>& T)
{
  int seeds[3];
  for (int j = 0; j < 3; ++j)
  {
    double best = 1e300;
    seeds[j] = -1;
    for (size_t f = 0; f < T.size(); ++f)
    {
      const double d = triDist(q[j], P[T[f][0]], P[T[f][1]], P[T[f][2]]);
      if (d < best)
      {
        best = d;
        seeds[j] = static_cast<int>(f);
      }
    }
  }
  return prismBoundOf(q, P, T, seeds, 3);
}

double sampledMax(const Vec3 q[3], const std::vector<Vec3>& P, const std::vector<std::array<int, 3>>& T)
{
  double seen = 0;
  const int ns = 40;
  for (int i = 0; i <= ns; ++i)
    for (int j = 0; i + j <= ns; ++j)
    {
      const Vec3 x = (1 - (i + j) / double(ns)) * q[0] + (i / double(ns)) * q[1] + (j / double(ns)) * q[2];
      seen = std::max(seen, distToMesh(x, P, T));
    }
  return seen;
}
} // namespace

TEST_CASE(PrismPatchRefusesFoldsBoundariesAndRounding)
{
  // 1. A second reader's case: two needle faces, almost vertical seen along the piece's normal,
  // lean back over their neighbours (true folds, 0.4 away from the piece) while rounding at their
  // first corner says they do not; the faces list the shared edges in the same direction. The
  // patch test must refuse it (it used to certify 7e-9).
  const std::vector<Vec3> P = {
    { 0x1.6030566e78ae7p-1, -0x1.29cf6c608ccfcp-1, 0x1.bc9838888ba92p-2 },
    { -0x1.6030566e78ae7p-1, 0x1.29cf6c608ccfcp-1, -0x1.bc9838888ba92p-2 },
    { -0x1.d46f3de572b56p+0, 0x1.1986f7e82ed53p+2, 0x1.1959399259d2ep+3 },
    { -0x1.6030563222ecep-1, 0x1.29cf6c9b53315p-1, -0x1.bc9838aa3e731p-2 },
    { -0x1.e60b4237c58aep+0, 0x1.1d3ff60fca316p+2, 0x1.17f58c9852fccp+3 },
    { 0x1.ab236a932edffp-1, -0x1.ddfcd7d66d583p-1, -0x1.13a85ad9a1f7ep-2 },
    { -0x1.153d4249c27cfp-1, 0x1.d68803aab11d4p-3, -0x1.233632faae528p+0 },
    { 0x1.f9e8c7f7cdce3p+0, -0x1.300ca556eae64p+2, -0x1.2fdb3e2d6b3ffp+3 },
    { -0x1.153d420d6cbb6p-1, 0x1.d6880495caa33p-3, -0x1.233633031b05p+0 },
    { 0x1.e84cc3a57af8bp+0, -0x1.2c53a72f4f8a1p+2, -0x1.313eeb2772161p+3 } };
  const std::vector<std::array<int, 3>> T = { { 0, 1, 2 }, { 1, 3, 0 }, { 3, 0, 4 }, { 5, 6, 7 },
    { 6, 8, 5 }, { 8, 5, 9 } };
  const Vec3 q[3] = { { 0x1.49a1482562656p-3, 0x1.3144408c490aap-3, 0x1.18a7351fbfb77p+0 },
    { -0x1.0dc8046520152p-1, 0x1.76207c839f126p-1, 0x1.53024dfb399a6p-1 },
    { 0x1.76bf64b78ef78p-3, -0x1.c2718ca6b1551p-2, -0x1.c2285c1d5c84ap-1 } };
  const int seeds[3] = { 0, 0, 3 };
  CHECK(sampledMax(q, P, T) > 0.39);
  CHECK(prismBoundOf(q, P, T, seeds, 3) < 0);

  // 1b. Another second reader's case: a closed tetrahedron 1e-78 across, edge-on seen along the
  // normal of a piece 1e10 across. Compared squared, the side margin (1e-9 of |d| |u| |n|)
  // underflowed to 0 and rounding noise gave the signs: the patch was accepted and certified 1.65e10
  // where the piece's corners are 2.1e10 away. It must be refused.
  {
    const std::vector<Vec3> Pt = { { -0x1.86d495b47388fp-261, 0x1.1da02aa21e61cp-262, 0x1.0a7c2a4de4615p-260 },
      { -0x1.111df955f912bp-260, 0x1.917fee3c21f72p-262, 0x1.d28f25a588a59p-261 },
      { 0x1.b047a4425a603p-260, -0x1.418f72e67305ap-261, 0x1.72af3694956ffp-262 },
      { 0x1.29b285239aaeap-263, -0x1.e4b72413f29ebp-265, 0x1.43f3841c04409p-260 } };
    const std::vector<std::array<int, 3>> Tt = { { 0, 1, 2 }, { 0, 3, 1 }, { 1, 3, 2 }, { 0, 2, 3 } };
    const Vec3 qt[3] = { { -1e10, -1e10, 3e9 }, { 2e10, -5e9, -1e9 }, { -5e9, 2e10, 4e9 } };
    const int seed[1] = { 0 };
    CHECK(prismBoundOf(qt, Pt, Tt, seed, 1) < 0);
  }

  // 2. Random grids with folds (a vertex pushed past its neighbours), holes, faces listed in either
  // orientation and tilted pieces: whenever the patch test accepts, the parts' bound must be at
  // least what dense sampling sees.
  unsigned s = 4242;
  auto rnd = [&]() {
    s = s * 1103515245u + 12345u;
    return ((s >> 8) & 0xFFFF) / 65535.0;
  };
  int accepted = 0, refused = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    const int g = 5;
    std::vector<Vec3> G;
    for (int j = 0; j <= g; ++j)
      for (int i = 0; i <= g; ++i)
        G.emplace_back(i + 0.3 * (rnd() - 0.5), j + 0.3 * (rnd() - 0.5), 0.5 * (rnd() - 0.5));
    if (trial % 2 == 0) // a fold: an interior vertex pushed past a neighbour
    {
      const int v = (1 + static_cast<int>(rnd() * (g - 1))) * (g + 1) + 1 + static_cast<int>(rnd() * (g - 1));
      G[v] += Vec3(1.6 * (rnd() - 0.5) * 2, 1.6 * (rnd() - 0.5) * 2, 0.5 * (rnd() - 0.5));
    }
    std::vector<std::array<int, 3>> TT;
    for (int j = 0; j < g; ++j)
      for (int i = 0; i < g; ++i)
      {
        const int a = j * (g + 1) + i, b = a + 1, c = a + g + 1, d = c + 1;
        std::array<int, 3> t1 = { a, b, d }, t2 = { a, d, c };
        if (rnd() < 0.3)
          std::swap(t1[1], t1[2]);
        if (rnd() < 0.3)
          std::swap(t2[1], t2[2]);
        if (trial % 3 != 1 || rnd() > 0.05)
          TT.push_back(t1);
        if (trial % 3 != 1 || rnd() > 0.05)
          TT.push_back(t2);
      }
    Vec3 qq[3];
    for (auto& x : qq)
      x = Vec3(1 + 3 * rnd(), 1 + 3 * rnd(), 0.3 * (rnd() - 0.5));
    const Vec3 n = (qq[1] - qq[0]).cross(qq[2] - qq[0]);
    if (n.norm() < 0.3)
      continue;
    const double b = prismBoundFromClosest(qq, G, TT);
    if (b < 0)
    {
      ++refused;
      continue;
    }
    ++accepted;
    const double seen = sampledMax(qq, G, TT);
    CHECK_MSG(seen <= b + 1e-12, std::to_string(seen) + " > " + std::to_string(b) + " in trial " + std::to_string(trial));
  }
  CHECK(accepted > 40);
  CHECK(refused > 40);

  // 3. Overhangs: a profile in the xz-plane extruded along y, whose x goes back now and then (the
  // surface folds over itself, as in case 1, and leaves part of a piece below it uncovered seen
  // along the normal), faces in random orientation. Accepting a fold there is what the bound's
  // dense-sampling check catches.
  int folds = 0, acceptedOver = 0;
  for (int trial = 0; trial < 600; ++trial)
  {
    std::vector<Vec3> G;
    const int np = 7, ny = 4;
    double x = -2, z = 0;
    bool fold = false;
    std::vector<std::pair<double, double>> prof;
    for (int i = 0; i < np; ++i)
    {
      prof.emplace_back(x, z);
      const double dx = rnd() < 0.25 ? -0.8 * rnd() : 0.3 + rnd();
      fold = fold || dx < 0;
      x += dx;
      z += 0.6 * (rnd() - 0.3);
    }
    folds += fold;
    for (int j = 0; j <= ny; ++j)
      for (const auto& pz : prof)
        G.emplace_back(pz.first, -2 + 4.0 * j / ny, pz.second);
    std::vector<std::array<int, 3>> TT;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i + 1 < np; ++i)
      {
        const int a = j * np + i, b = a + 1, c = a + np, d = c + 1;
        std::array<int, 3> t1 = { a, b, d }, t2 = { a, d, c };
        if (rnd() < 0.5)
          std::swap(t1[1], t1[2]);
        if (rnd() < 0.5)
          std::swap(t2[1], t2[2]);
        TT.push_back(t1);
        TT.push_back(t2);
      }
    Vec3 qq[3];
    for (auto& y : qq)
      y = Vec3(-1 + 3 * rnd(), -1 + 2 * rnd(), 0.4 * (rnd() - 0.5));
    if ((qq[1] - qq[0]).cross(qq[2] - qq[0]).norm() < 0.2)
      continue;
    const double b = prismBoundFromClosest(qq, G, TT);
    if (b < 0)
      continue;
    acceptedOver += fold;
    const double seen = sampledMax(qq, G, TT);
    CHECK_MSG(seen <= b + 1e-12, std::to_string(seen) + " > " + std::to_string(b) + " in overhang trial " + std::to_string(trial));
  }
  CHECK(folds > 200);
  CHECK(acceptedOver > 20); // (a fold away from the piece does not matter)
}

TEST_CASE(TinyBoundOnFlatFacesIsCertifiedWithoutRefiningToIt)
{
  // A flat 4 x 4 grid with two interior vertices pulled towards their neighbours (slivers of a few
  // degrees), a bound of 1e-9 of the diagonal and no simplification (which would leave the square's
  // two triangles). Every new vertex stays in the plane, but a remesh vertex inside an input face
  // (or an input vertex inside a remesh face) used to be certifiable only by refining to pieces of
  // the size of delta (about 60 bisection levels, beyond the depth limit), so no relocation could
  // be certified and the angle pass split up to the vertex cap (2155 faces, 6 degrees). The wedge
  // bounds around vertices certify such faces at once.
  Soup s = grid(4, 4);
  s.P[6] = Vec3(1.93, 1.04, 0);
  s.P[18] = Vec3(3.05, 2.96, 0);
  CHECK(minAngleOf(s.P, s.T) < 5);
  auto c = runAndCheck(s, 35, 1e-9, true, 8, false);
  CHECK(c.R.ok);
  CHECK_MSG(c.R.triangles.size() < 100, std::to_string(c.R.triangles.size()) + " faces");
}

TEST_CASE(LargeInputFacesAreBoundedAgainOnlyNearTheChange)
{
  // Two input triangles, a 12 x 1 strip folded along its diagonal (angles of 4.8 degrees), remeshed
  // at 30 degrees within 1e-4 of the diagonal: the strip's two faces end up under dozens of remesh
  // faces each, so every operator changes the certificate of a face much larger than its patch.
  // Such a face is bounded again only near the patch, the rest keeping its old bound and
  // witnesses (boundInputTriangle()'s kept pieces). The decisions are those of bounding the whole
  // face (here 3.8 times slower; a two-triangle fuzz input at delta 1e-9 took 151 s instead of 10).
  // The dense sampling of runAndCheck() checks that what was kept still holds.
  Soup s;
  s.P = { Vec3(0, 0, 0), Vec3(12, 0, 0), Vec3(12, 1, 0.3), Vec3(0, 1, 0) };
  s.T = { { 0, 1, 2 }, { 0, 2, 3 } };
  auto c = runAndCheck(s, 30, 1e-4, true, 40);
  CHECK(c.R.ok);
  CHECK_MSG(c.R.triangles.size() > 20, std::to_string(c.R.triangles.size()) + " faces");
}

TEST_CASE(AnglePassNeverEndsBelowWhereItStarted)
{
  // A stretched tetrahedron (smallest angle 44.6 degrees) at 45 degrees within 1e-9 of the
  // diagonal: no collapse, flip or relocation can be certified that close, and the splits leave
  // smaller angles than they were meant to remove (a fuzz input like it went from 35.3 to 30
  // degrees). The filter then returns the mesh the angle pass started from, and says so.
  Soup s = tetrahedron();
  s.P[0] = Vec3(1.6, 1.6, 1.6);
  const double in = minAngleOf(s.P, s.T);
  CHECK_MSG(in > 44 && in < 45, std::to_string(in));
  ebr::BruteForceQuery q(s.P, s.T);
  ebr::Options opt;
  opt.minAngle = 45;
  opt.maxError = 1e-9 * diagonal(s.P);
  opt.maxVertices = 300;
  const ebr::Result r = ebr::remesh(s.P, s.T, q, opt);
  CHECK_MSG(r.ok, r.message);
  CHECK(!r.stats.reachedMinAngle);
  const double out = minAngleOf(r.points, r.triangles);
  CHECK_MSG(out >= in - 1e-9, std::to_string(out) + " < " + std::to_string(in));
  CHECK(r.stats.keptStart);
  CHECK(r.triangles.size() == s.T.size());
  bool said = false;
  for (const auto& w : r.warnings)
    said = said || w.find("the output is the mesh it started from") != std::string::npos;
  CHECK(said);
}

TEST_CASE(SharpBoundaryCornerIsNotSplitForNothing)
{
  // One triangle with a 5-degree corner: that corner is on the boundary and stays (within the bound),
  // so no face there can reach theta. Splitting towards it only adds faces with smaller angles (the
  // fuzzer found 1 -> 825 faces at the same minimum angle); the filter must leave it and say so.
  Soup s;
  const double a = 5.0 * 3.14159265358979323846 / 180.0;
  s.P = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(std::cos(a), std::sin(a), 0) };
  s.T = { { 0, 1, 2 } };
  for (double rel : { 1e-3, 1e-9 })
  {
    auto c = runAndCheck(s, 30, rel, false, 8);
    CHECK(c.R.ok);
    CHECK(!c.R.stats.reachedMinAngle);
    CHECK_MSG(c.R.triangles.size() <= 4, std::to_string(c.R.triangles.size()) + " faces");
    CHECK(std::abs(c.R.stats.outputMinAngle - 5.0) < 1e-6);
  }
}

TEST_CASE(InvalidOptionsAndEmptyInput)
{
  Soup s = octahedron();
  ebr::BruteForceQuery q(s.P, s.T);
  ebr::Options opt;
  opt.maxError = 0; // no bound
  auto r = ebr::remesh(s.P, s.T, q, opt);
  CHECK(!r.ok && !r.message.empty());
  opt.maxError = 0.01;
  opt.minAngle = 75;
  r = ebr::remesh(s.P, s.T, q, opt);
  CHECK(!r.ok && r.message.find("minimal angle") != std::string::npos);
  opt.minAngle = 30;
  Tris bad = { { 0, 1, 99 } };
  r = ebr::remesh(s.P, bad, q, opt);
  CHECK(!r.ok);
  std::vector<Vec3> none;
  Tris empty;
  ebr::BruteForceQuery q0(none, empty);
  r = ebr::remesh(none, empty, q0, opt);
  CHECK(r.ok && r.points.empty() && r.triangles.empty());
}

TEST_CASE(AbortLeavesAValidMesh)
{
  Soup s = uvSphere(20, 12);
  ebr::BruteForceQuery q(s.P, s.T);
  ebr::Options opt;
  opt.maxError = 0.01 * diagonal(s.P);
  int calls = 0;
  opt.progress = [&](double f) {
    CHECK(f >= 0 && f <= 1);
    return ++calls < 2;
  };
  auto r = ebr::remesh(s.P, s.T, q, opt);
  CHECK(r.ok);
  CHECK(r.stats.aborted);
  ebr::Mesh m;
  auto rep = m.fromTriangles(r.points, r.triangles);
  CHECK(rep.ok && m.validate().empty());
  CHECK(eulerCharacteristic(m) == 2);
}

// An abort inside a batch of decisions (Remesher::pollAbort): a callback slower than the poll
// interval makes the calling thread ask it between every two of its decisions, so an abort at the
// k-th call lands inside the simplification's, the angle pass's or the coarsening's batches for
// the k tried (checked once by a print where the batch stops: all six but one stop inside a batch
// on two threads). Each aborted run must leave a valid mesh of the same topology within the bound.
TEST_CASE(AbortInsideBatchesLeavesAValidMesh)
{
  Soup s = uvSphere(32, 18);
  ebr::BruteForceQuery q(s.P, s.T);
  ebr::Mesh in;
  in.fromTriangles(s.P, s.T);
  const double delta = 0.002 * diagonal(s.P);
  for (int stopAt : { 5, 11, 17, 26, 35, 47 })
  {
    ebr::Options opt;
    opt.maxError = delta;
    opt.minAngle = 35;
    opt.threads = 2;
    int calls = 0;
    opt.progress = [&](double) {
      std::this_thread::sleep_for(std::chrono::milliseconds(22));
      return ++calls < stopAt;
    };
    auto r = ebr::remesh(s.P, s.T, q, opt);
    CHECK(r.ok);
    CHECK_MSG(r.stats.aborted, "abort at call " + std::to_string(stopAt) + " of " + std::to_string(calls));
    ebr::Mesh m;
    auto rep = m.fromTriangles(r.points, r.triangles);
    CHECK(rep.ok && m.validate().empty());
    CHECK(eulerCharacteristic(m) == eulerCharacteristic(in));
    CHECK(r.stats.maxError <= delta * (1 + 1e-12));
    const double d1 = sampledOneSided(r.points, r.triangles, s.P, s.T, 3);
    const double d2 = sampledOneSided(s.P, s.T, r.points, r.triangles, 3);
    CHECK_MSG(d1 <= delta * (1 + 1e-9) && d2 <= delta * (1 + 1e-9),
      "abort at call " + std::to_string(stopAt) + ": sampled " + std::to_string(std::max(d1, d2) / delta) + " delta");
  }
}

TEST_CASE(VertexCapStopsSplits)
{
  Soup s = uvSphere(16, 9);
  ebr::BruteForceQuery q(s.P, s.T);
  ebr::Options opt;
  opt.maxError = 0.001 * diagonal(s.P);
  opt.initialSimplification = false;
  opt.maxVertices = static_cast<int>(s.P.size()) + 5;
  auto r = ebr::remesh(s.P, s.T, q, opt);
  CHECK(r.ok);
  CHECK(static_cast<int>(r.points.size()) <= opt.maxVertices);
  CHECK(r.stats.maxError <= opt.maxError * (1 + 1e-12));
}

namespace
{
// Independent crossing test: segment against triangle by barycentric solve (not the core's predicate).
bool segHitsTri(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  Eigen::Matrix3d m;
  m << -d, e1, e2;
  if (std::abs(m.determinant()) < 1e-18)
    return false;
  const Vec3 x = m.fullPivLu().solve(p - a); // p + t d = a + u e1 + v e2
  const double t = x[0], u = x[1], v = x[2], tol = 1e-9;
  return t > tol && t < 1 - tol && u > tol && v > tol && u + v < 1 - tol;
}

int crossingPairs(const std::vector<Vec3>& P, const Tris& T)
{
  int n = 0;
  for (size_t i = 0; i < T.size(); ++i)
    for (size_t j = i + 1; j < T.size(); ++j)
    {
      int shared = 0;
      for (int a : T[i])
        for (int b : T[j])
          shared += a == b;
      if (shared > 0)
        continue;
      bool hit = false;
      for (int k = 0; k < 3 && !hit; ++k)
        hit = segHitsTri(P[T[i][k]], P[T[i][(k + 1) % 3]], P[T[j][0]], P[T[j][1]], P[T[j][2]]) ||
          segHitsTri(P[T[j][k]], P[T[j][(k + 1) % 3]], P[T[i][0]], P[T[i][1]], P[T[i][2]]);
      n += hit;
    }
  return n;
}
} // namespace

TEST_CASE(CrossingTestCoversTheEdgesOfTheOtherSurface)
{
  // A flat sheet of two faces with a common edge along the x axis. A segment through the sheet at a
  // point of that edge (or 1e-14 beside it) crosses the surface: at least one of the two faces must
  // report it. A test strict at the edges reported neither, and let a relocation push a face through
  // a nearly coplanar sheet (fuzz regression crossing_theta50_scale2e17).
  const Vec3 a(0, 0, 0), b(1, 0, 0), up(0.5, 1, 0), down(0.5, -1, 0);
  const double eps = 1e-12;
  for (double y : { 0.0, 1e-14, -1e-14 })
  {
    const Vec3 p(0.5, y, 1), q(0.3, y, -1);
    CHECK(ebr::segmentCrossesTriangle(p, q, a, b, up, eps) || ebr::segmentCrossesTriangle(p, q, b, a, down, eps));
  }
  // through a corner shared by both faces
  CHECK(ebr::segmentCrossesTriangle(Vec3(1, 0, 1), Vec3(1, 0, -1), a, b, up, eps));
  // what is still no crossing: beside the face, ending on its plane, lying in its plane
  CHECK(!ebr::segmentCrossesTriangle(Vec3(0.5, 1.001, 1), Vec3(0.5, 1.001, -1), a, b, up, eps));
  CHECK(!ebr::segmentCrossesTriangle(Vec3(0.5, 0.5, 1), Vec3(0.5, 0.5, 0), a, b, up, eps));
  CHECK(!ebr::segmentCrossesTriangle(Vec3(0.2, 0.2, 0), Vec3(0.6, 0.3, 0), a, b, up, eps));
  // two faces of a flat fan that share only its centre do not cross (their rims lie in one plane)
  const Vec3 t[3] = { a, b, up }, u[3] = { a, Vec3(-0.5, 1, 0), Vec3(-1, 0, 0) };
  CHECK(!ebr::trianglesCross(t, u, eps));
}

TEST_CASE(FacesThatTouchOrOverlapMeet)
{
  // What the crossing constraint refuses since max planck at 40 degrees came out with ten face
  // pairs that meshmetrics (CGAL, exact) reported intersecting and trianglesCross() did not: a
  // vertex projected onto the other sheet of a knife-edge fold, 5e-15 from the plane of a face of
  // that sheet and inside it, and two faces of one star lying in one plane and overlapping.
  const double eps = 1e-12, tol = 1e-9;
  const Vec3 t[3] = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0) };
  // a corner on the face's interior, off its plane by 5e-15, the rest of the face above it
  const Vec3 touch[3] = { Vec3(0.25, 0.25, 5e-15), Vec3(0.3, 0.2, 1), Vec3(0.2, 0.4, 1) };
  CHECK(!ebr::trianglesCross(t, touch, eps)); // (what the old test saw)
  CHECK(ebr::trianglesMeet(t, touch, eps, tol));
  CHECK(ebr::trianglesMeet(touch, t, eps, tol));
  // the same face lifted by 1e-6 does not meet it
  const Vec3 above[3] = { Vec3(0.25, 0.25, 1e-6), Vec3(0.3, 0.2, 1), Vec3(0.2, 0.4, 1) };
  CHECK(!ebr::trianglesMeet(t, above, eps, tol));
  // a proper crossing still meets
  const Vec3 through[3] = { Vec3(0.25, 0.25, -1), Vec3(0.3, 0.2, 1), Vec3(0.2, 0.4, 1) };
  CHECK(ebr::trianglesMeet(t, through, eps, tol));
  // an edge lying on the face, across it, the third corner above
  const Vec3 edgeOn[3] = { Vec3(-0.5, 0.3, 0), Vec3(1.5, 0.3, 0), Vec3(0.5, 0.3, 1) };
  CHECK(ebr::trianglesMeet(t, edgeOn, eps, tol));
  // one plane, sharing the corner (0, 0, 0): overlapping wedges meet, wedges side by side do not
  const Vec3 overlap[3] = { Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(-0.2, 1, 0) };
  const Vec3 beside[3] = { Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0.5, 0) };
  CHECK(!ebr::trianglesCross(t, overlap, eps));
  CHECK(ebr::trianglesMeet(t, overlap, eps, tol));
  CHECK(!ebr::trianglesMeet(t, beside, eps, tol)); // (shares the edge to (0, 1, 0): the fold test's)
  const Vec3 beside1[3] = { Vec3(0, 0, 0), Vec3(-0.1, 1, 0), Vec3(-1, 0.5, 0) };
  CHECK(!ebr::trianglesMeet(t, beside1, eps, tol));
  // sharing a corner, bent away from each other, or one overlapping the other out of the plane
  const Vec3 bent[3] = { Vec3(1, 0, 0), Vec3(1, 1, 1), Vec3(2, 0, 1) };
  CHECK(!ebr::trianglesMeet(t, bent, eps, tol));
  const Vec3 folded[3] = { Vec3(1, 0, 0), Vec3(0.1, 0.1, 0), Vec3(0.3, 0.3, 1) };
  CHECK(ebr::trianglesMeet(t, folded, eps, tol));
  // coplanar and apart, near and apart, near within the tolerance
  const Vec3 far[3] = { Vec3(2, 2, 0), Vec3(3, 2, 0), Vec3(2, 3, 0) };
  const Vec3 near[3] = { Vec3(0.5 + 1e-6, 0.5 + 1e-6, 0), Vec3(2, 1, 0), Vec3(1, 2, 0) };
  const Vec3 nearer[3] = { Vec3(0.5 + 1e-11, 0.5 + 1e-11, 0), Vec3(2, 1, 0), Vec3(1, 2, 0) };
  CHECK(!ebr::trianglesMeet(t, far, eps, tol));
  CHECK(!ebr::trianglesMeet(t, near, eps, tol));
  CHECK(ebr::trianglesMeet(t, nearer, eps, tol));
  // (a second reader's cases) two skew edges passing within tol, every corner far from the other
  // plane: they meet; 1e-6 apart they do not
  for (double h : { 1e-10 * std::sqrt(2.0), 1e-6 })
  {
    const Vec3 a1[3] = { Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 0) };
    const Vec3 b1[3] = { Vec3(0, -1, h + 1), Vec3(0, 1, h - 1), Vec3(2, 0, h + 2) };
    CHECK(ebr::trianglesMeet(a1, b1, eps, tol) == (h < 1e-9));
  }
  // a corner through a sliver: 1e-7 deep, within eps of the sliver's plane in orient3d units
  // (|n| = 1e-6), and no edge of the sliver through the other face
  const Vec3 sliver[3] = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1e-6, 0) };
  const Vec3 spike[3] = { Vec3(0.5, 5e-7, -1e-7), Vec3(0.4, 5e-7, 1), Vec3(0.6, 5e-7, 1) };
  CHECK(!ebr::trianglesCross(spike, sliver, eps) && !ebr::trianglesCross(sliver, spike, eps));
  CHECK(ebr::trianglesMeet(spike, sliver, eps, tol));
  // a corner on a corner of another face that is not the same vertex touches it
  const Vec3 onCorner[3] = { Vec3(1, 0, 0), Vec3(2, 0, 1), Vec3(2, 1, 1) };
  CHECK(ebr::trianglesMeet(t, onCorner, eps, tol, 0));
  CHECK(!ebr::trianglesMeet(t, onCorner, eps, tol, 1));
  // the segment distance against its definition on a few pairs
  CHECK(std::abs(ebr::segmentSegmentDistance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, -1, 1), Vec3(0.5, 1, 1)) - 1) < 1e-15);
  CHECK(std::abs(ebr::segmentSegmentDistance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1, 0), Vec3(3, 1, 0)) - std::sqrt(2.0)) < 1e-15);
  CHECK(std::abs(ebr::segmentSegmentDistance(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.2, 0.5, 0), Vec3(0.8, 0.5, 0)) - 0.5) < 1e-15);
  CHECK(ebr::segmentSegmentDistance(Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)) < 1e-15);
  CHECK(std::abs(ebr::segmentSegmentDistance(Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(3, 4, 0)) - 5) < 1e-15);
}

TEST_CASE(ThinShellDoesNotCrossItself)
{
  // a flattened ellipsoid: two sheets closer than twice the bound almost everywhere, so collapses and
  // relocations could push one sheet through the other; the crossing constraint must refuse that
  Soup s = icosphere(3);
  for (auto& p : s.P)
    p[2] *= 0.003;
  CHECK(crossingPairs(s.P, s.T) == 0);
  auto c = runAndCheck(s, 30, 0.003, false, 3);
  CHECK(c.R.ok);
  const int crossings = crossingPairs(c.R.points, c.R.triangles);
  CHECK_MSG(crossings == 0, std::to_string(crossings) + " crossing face pairs");
}

int main(int argc, char* argv[])
{
  return testing_ebr::runAll(argc, argv);
}
