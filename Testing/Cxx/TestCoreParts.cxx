// SPDX-License-Identifier: BSD-3-Clause
// Tests of the core's parts on their own (no VTK): the certificate store and its validator after
// every operator, a collapse the bound refuses, the certificates a split inherits, the crossing
// grid against brute force. The soundness checks sample distances with code of this file, not with
// the remesher's kernels.
#include "TestHarness.h"
#include "TestMeshes.h"

#include "ebrCertificateStore.h"
#include "ebrCrossingGrid.h"
#include "ebrDriver.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <set>
#include <stdexcept>

using namespace testmeshes;
using ebr::Mesh;
using ebr::detail::CertificateStore;
using ebr::detail::CrossingGrid;

namespace ebr
{
namespace detail
{
// The seam of the tests into a run (a friend of Remesher).
struct RemesherTestAccess
{
  static bool start(Remesher& r)
  {
    if (!r.checkOptions())
      return false;
    r.startLanes();
    return r.setUp();
  }
  static const Mesh& mesh(const Remesher& r) { return r.Remesh; }
  static const CertificateStore& certificates(const Remesher& r) { return r.Certs; }
  static const CrossingGrid& grid(const Remesher& r) { return r.Grid; }
  static double delta(const Remesher& r) { return r.Delta; }
  static int tryCollapse(Remesher& r, int h) { return r.tryCollapse(h, 0, true); }
  static long long boundFailures(const Remesher& r)
  {
    return r.osum(&Remesher::OpScratch::FailR2I) + r.osum(&Remesher::OpScratch::FailI2R) +
      r.osum(&Remesher::OpScratch::FailVertex) + r.osum(&Remesher::OpScratch::FailScreen);
  }
  static bool split(Remesher& r, int f) { return r.splitLongestSide(f, 0); }
};
} // namespace detail
} // namespace ebr
using Access = ebr::detail::RemesherTestAccess;

namespace
{
// Independent point-triangle distance: projection onto the plane if inside, else the nearest edge.
double segDist(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}
double triDist(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 n = (b - a).cross(c - a);
  const double nn = n.squaredNorm();
  if (nn > 1e-30)
  {
    const Vec3 q = p - ((p - a).dot(n) / nn) * n;
    const double s0 = (b - a).cross(q - a).dot(n), s1 = (c - b).cross(q - b).dot(n),
                 s2 = (a - c).cross(q - c).dot(n);
    if (s0 >= 0 && s1 >= 0 && s2 >= 0)
      return std::abs((p - a).dot(n)) / std::sqrt(nn);
  }
  return std::min({ segDist(p, a, b), segDist(p, b, c), segDist(p, c, a) });
}
// Points of a triangle on a barycentric lattice of n steps (corners included).
template <class F>
void samples(const Vec3& a, const Vec3& b, const Vec3& c, int n, F&& f)
{
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j)
    {
      const double u = double(i) / n, v = double(j) / n;
      f((1 - u - v) * a + u * b + v * c);
    }
}

// A bumpy open disc: the planar grid with a smooth height field.
Soup bumpyGrid(int n, double amplitude)
{
  Soup s = grid(n, n);
  for (auto& p : s.P)
    p.z() = amplitude * std::sin(0.9 * p.x()) * std::cos(0.7 * p.y());
  return s;
}

// The points moved by up to `amount` in each coordinate (a fixed seed): small angles everywhere.
Soup jittered(Soup s, double amount, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (auto& p : s.P)
    p += Vec3(u(rng), u(rng), u(rng));
  return s;
}

// A hexagonal fan whose centre is raised by h (a tent): point 0 is the centre.
Soup tent(double h)
{
  Soup s;
  s.P.push_back(Vec3(0, 0, h));
  for (int i = 0; i < 6; ++i)
    s.P.push_back(Vec3(std::cos(i * ebr::Pi / 3), std::sin(i * ebr::Pi / 3), 0));
  for (int i = 0; i < 6; ++i)
    s.T.push_back({ 0, 1 + i, 1 + (i + 1) % 6 });
  return s;
}

// The stored certificates checked by sampling: each live face within its bound of the input, each
// input face within its bound of its witnesses alone (the slack: the sampling's lattice).
void checkCertificatesBySampling(const Soup& in, const Mesh& m, const CertificateStore& c, const char* where)
{
  auto tri = [&](int f) {
    const auto v = m.faceVertices(f);
    return std::array<Vec3, 3>{ m.position(v[0]), m.position(v[1]), m.position(v[2]) };
  };
  double worstR2I = -1, worstI2R = -1;
  for (int f = 0; f < m.faceCapacity(); ++f)
  {
    if (m.isDeletedFace(f))
      continue;
    const auto q = tri(f);
    samples(q[0], q[1], q[2], 6, [&](const Vec3& x) {
      double d = 1e300;
      for (const auto& t : in.T)
        d = std::min(d, triDist(x, in.P[t[0]], in.P[t[1]], in.P[t[2]]));
      worstR2I = std::max(worstR2I, d - c.faceBound(f));
    });
  }
  for (int t = 0; t < static_cast<int>(in.T.size()); ++t)
  {
    const auto& T = in.T[t];
    samples(in.P[T[0]], in.P[T[1]], in.P[T[2]], 6, [&](const Vec3& x) {
      double d = 1e300;
      for (int w : c.witnesses(t))
      {
        const auto q = tri(w);
        d = std::min(d, triDist(x, q[0], q[1], q[2]));
      }
      worstI2R = std::max(worstI2R, d - c.inputBound(t));
    });
  }
  CHECK_MSG(worstR2I <= 1e-9, std::string(where) + ": a face is farther from the input than its bound by " + std::to_string(worstR2I));
  CHECK_MSG(worstI2R <= 1e-9, std::string(where) + ": an input face is farther from its witnesses than its bound by " + std::to_string(worstI2R));
}

ebr::Options optionsFor(const Soup& s, double theta, double relative)
{
  Vec3 lo = s.P[0], hi = s.P[0];
  for (const auto& p : s.P)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  ebr::Options o;
  o.minAngle = theta;
  o.maxError = relative * (hi - lo).norm();
  o.threads = 1;
  return o;
}

// Runs with EBR_VALIDATE=1 (the store, the grid and the mesh validated after every operator, a
// violation thrown), then checks the final certificates by sampling.
void runValidated(const Soup& s, ebr::Options o, const char* name)
{
  setenv("EBR_VALIDATE", "1", 1);
  ebr::BruteForceQuery q(s.P, s.T);
  ebr::Result res;
  ebr::detail::Remesher r(s.P, s.T, q, o, res);
  bool ran = false;
  std::string thrown;
  try
  {
    ran = r.run();
  }
  catch (const std::logic_error& e)
  {
    thrown = e.what();
  }
  unsetenv("EBR_VALIDATE");
  CHECK_MSG(thrown.empty(), std::string(name) + ": " + thrown);
  CHECK_MSG(ran, std::string(name) + ": " + res.message);
  if (!ran || !thrown.empty())
    return;
  const auto& st = res.stats;
  const long long ops = st.simplifyCollapses + st.collapses + st.relocations + st.splits + st.flips +
    st.finalRelocations + st.coarseningCollapses;
  CHECK_MSG(ops > 0, std::string(name) + ": no operator ran, so nothing was validated");
  const Mesh& m = Access::mesh(r);
  CHECK_MSG(Access::certificates(r).validate(m, Access::delta(r)).empty(), name);
  checkCertificatesBySampling(s, m, Access::certificates(r), name);
}
} // namespace

TEST_CASE(CertificateStoreHoldsAfterEveryOperator)
{
  const Soup ico = jittered(icosphere(1), 0.08, 1);
  runValidated(ico, optionsFor(ico, 35, 0.01), "jittered icosphere at 35");
  runValidated(bumpyGrid(6, 0.3), optionsFor(bumpyGrid(6, 0.3), 30, 0.005), "bumpy grid");
  runValidated(uvSphere(10, 6), optionsFor(uvSphere(10, 6), 30, 0.004), "uv sphere (pole needles)");
  ebr::Options local = optionsFor(uvSphere(10, 6), 30, 0.004);
  local.initialSimplification = false;
  runValidated(uvSphere(10, 6), local, "uv sphere without simplification");
  runValidated(moebius(16), optionsFor(moebius(16), 30, 0.01), "moebius strip (seam, no batches)");
  const Soup cap = uvSphere(6, 4);
  runValidated(cap, optionsFor(cap, 40, 1e-3), "coarse uv sphere at 40, tiny bound (splits, escalation)");
  const Soup ico2 = jittered(icosphere(2), 0.03, 3);
  ebr::Options two = optionsFor(ico2, 33, 0.003);
  two.threads = 2;
  runValidated(ico2, two, "jittered icosphere on two threads");
}

TEST_CASE(StoreValidatorSeesABrokenCertificate)
{
  const Soup s = bumpyGrid(3, 0.2);
  Mesh m;
  CHECK(m.fromTriangles(s.P, s.T).ok);
  const int v = 5; // (an interior point of the 4 x 4 grid)
  std::vector<int> faces;
  m.vertexFaces(v, faces);
  // A relocation of v that stays in place, committed with the certificate it needs: its faces'
  // bounds, and the input faces that named them (each input face f is face f's only witness).
  auto proposal = [&]() {
    ebr::detail::Proposal p;
    p.Moved = v;
    p.MovedPos = m.position(v);
    p.OldFaces = faces;
    for (int f : faces)
    {
      const auto fv = m.faceVertices(f);
      p.Tris.push_back({ f, { fv[0], fv[1], fv[2] }, { Vec3::Zero(), Vec3::Zero() } });
    }
    return p;
  };
  auto certificate = [&](double bound, bool withAffected) {
    ebr::detail::Certificate c;
    c.TriBound.assign(faces.size(), bound);
    c.MovedInfo.D = 0;
    c.MovedInfo.F = faces[0];
    if (withAffected)
      for (size_t k = 0; k < faces.size(); ++k)
      {
        c.Affected.push_back(faces[k]);
        c.AffectedBound.push_back(bound);
        c.Witnesses.push_back({ ebr::detail::newTriangleRef(static_cast<int>(k)) });
      }
    return c;
  };
  {
    CertificateStore c;
    c.start(m, static_cast<int>(s.T.size()));
    CHECK(c.validate(m, 1e-3).empty());
    c.commit(m, proposal(), certificate(0.5, true));
    CHECK(c.validate(m, 1.0).empty());
    CHECK(!c.validate(m, 1e-3).empty()); // a bound of 0.5 where 1e-3 is allowed
    for (size_t k = 0; k < faces.size(); ++k)
      CHECK(c.isWitness(faces[k], faces[k]) && c.faceBound(faces[k]) == 0.5);
  }
  {
    // the same faces replaced without re-certifying the input faces that named them: their
    // witnesses lose their back-references, and the validator says so
    CertificateStore c;
    c.start(m, static_cast<int>(s.T.size()));
    c.commit(m, proposal(), certificate(0.0, false));
    const std::string why = c.validate(m, 1.0);
    CHECK_MSG(why.find("back-reference") != std::string::npos, why);
  }
}

TEST_CASE(CollapseRefusedByTheBound)
{
  // Collapsing a spoke of the tent flattens it: the tip ends up h from the remesh.
  const double h = 0.05;
  const Soup s = tent(h);
  for (double relative : { 0.1, 10.0 })
  {
    ebr::Options o;
    o.minAngle = 30;
    o.maxError = relative * h;
    o.threads = 1;
    ebr::BruteForceQuery q(s.P, s.T);
    ebr::Result res;
    ebr::detail::Remesher r(s.P, s.T, q, o, res);
    CHECK(Access::start(r));
    const Mesh& m = Access::mesh(r);
    // the halfedge from the centre (point 0) to rim point 1: the rim vertex survives
    int spoke = ebr::Invalid;
    for (int hh = 0; hh < m.halfedgeCapacity(); ++hh)
      if (m.originalVertex(m.from(hh)) == 0 && m.originalVertex(m.to(hh)) == 1)
        spoke = hh;
    CHECK(spoke != ebr::Invalid && m.isCollapseOk(spoke));
    const int facesBefore = m.numFaces();
    const int survivor = Access::tryCollapse(r, spoke);
    if (relative < 1)
    {
      CHECK_MSG(survivor == ebr::Invalid, "a collapse that moves the surface by 10 delta was made");
      CHECK(m.numFaces() == facesBefore);
      CHECK(Access::boundFailures(r) > 0); // refused by a bound, not by topology or quality
    }
    else
    {
      CHECK_MSG(survivor != ebr::Invalid, "a collapse within the bound was refused");
      CHECK(m.numFaces() == facesBefore - 2);
      CHECK(Access::certificates(r).validate(m, Access::delta(r)).empty());
      CHECK(Access::grid(r).validate(m).empty());
      checkCertificatesBySampling(s, m, Access::certificates(r), "after the tent's collapse");
    }
  }
}

TEST_CASE(SplitInheritsCertificates)
{
  // In the store alone: each half takes its parent's bound, each input face that named a parent
  // names both halves.
  {
    const Soup s = bumpyGrid(3, 0.2);
    Mesh m;
    CHECK(m.fromTriangles(s.P, s.T).ok);
    CertificateStore c;
    c.start(m, static_cast<int>(s.T.size()));
    int e = ebr::Invalid;
    for (int k = 0; k < m.edgeCapacity() && e == ebr::Invalid; ++k)
      if (!m.isBoundaryEdge(k))
        e = k;
    const int f0 = m.face(2 * e), f1 = m.face(2 * e + 1);
    const Vec3 mid = 0.5 * (m.position(m.from(2 * e)) + m.position(m.to(2 * e)));
    const int v = m.split(e, mid);
    CertificateStore::Split sp;
    sp.Parents[0] = f0;
    sp.Parents[1] = f1;
    sp.Halves[0] = m.lastNewFaces()[0];
    sp.Halves[1] = m.lastNewFaces()[1];
    sp.NewVertex = v;
    sp.NewVertexDistance.D = 0;
    sp.NewVertexDistance.F = f0;
    c.commitSplit(m, sp);
    CHECK(c.validate(m, 1e-9).empty());
    for (int k = 0; k < 2; ++k)
    {
      CHECK(c.faceBound(sp.Halves[k]) == c.faceBound(sp.Parents[k]));
      for (int t = 0; t < c.inputFaces(); ++t)
        if (c.isWitness(t, sp.Parents[k]))
          CHECK(c.isWitness(t, sp.Halves[k]));
    }
    checkCertificatesBySampling(s, m, c, "after a split in the store");
  }
  // Through the remesher's own split (with its flips and relocation around the new vertex).
  {
    const Soup s = bumpyGrid(5, 0.3);
    ebr::Options o = optionsFor(s, 30, 0.01);
    ebr::BruteForceQuery q(s.P, s.T);
    ebr::Result res;
    ebr::detail::Remesher r(s.P, s.T, q, o, res);
    CHECK(Access::start(r));
    int splits = 0;
    for (int f = 0; f < 10; ++f)
      splits += Access::split(r, f) ? 1 : 0;
    CHECK(splits > 0);
    const Mesh& m = Access::mesh(r);
    CHECK(m.validate().empty());
    CHECK(Access::certificates(r).validate(m, Access::delta(r)).empty());
    CHECK(Access::grid(r).validate(m).empty());
    checkCertificatesBySampling(s, m, Access::certificates(r), "after the remesher's splits");
  }
}

TEST_CASE(CrossingGridAgainstBruteForce)
{
  Soup s = bumpyGrid(12, 2.0);
  Mesh m;
  CHECK(m.fromTriangles(s.P, s.T).ok);
  CrossingGrid g;
  g.setFrame(Vec3(0, 0, -2), 12);
  g.rebuild(m);
  CHECK(g.validate(m).empty());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 13), size(0, 1.5);
  auto check = [&](const char* when) {
    int missed = 0, queries = 0;
    std::vector<uint64_t> keys;
    for (int k = 0; k < 200; ++k)
    {
      const Vec3 lo(u(rng), u(rng), 0.3 * u(rng) - 2);
      const Vec3 hi = lo + Vec3(size(rng), size(rng), size(rng));
      std::set<int> found;
      g.cellsOfBox(lo, hi, keys);
      for (uint64_t key : keys)
        if (const std::vector<int>* c = g.cell(key))
          found.insert(c->begin(), c->end());
      for (int f = 0; f < m.faceCapacity(); ++f)
      {
        if (m.isDeletedFace(f))
          continue;
        Vec3 flo = Vec3::Constant(1e300), fhi = Vec3::Constant(-1e300);
        for (int v : m.faceVertices(f))
        {
          flo = flo.cwiseMin(m.position(v));
          fhi = fhi.cwiseMax(m.position(v));
        }
        const bool meets = !((flo.array() > hi.array()).any() || (fhi.array() < lo.array()).any());
        if (meets)
        {
          ++queries;
          missed += found.count(f) ? 0 : 1;
        }
        if (found.count(f))
          CHECK(!m.isDeletedFace(f));
      }
    }
    CHECK_MSG(queries > 100, when);
    CHECK_MSG(missed == 0, std::string(when) + ": the grid missed " + std::to_string(missed) + " meeting boxes");
  };
  check("after the build");
  // collapses, each followed by the grid's update (its faces around both ends out, the survivor's in)
  int collapses = 0;
  std::vector<int> faces;
  for (int h = 0; h < m.halfedgeCapacity() && collapses < 40; h += 7)
  {
    if (m.isDeletedEdge(ebr::Mesh::edge(h)) || !m.isCollapseOk(h) || m.isBoundaryVertex(m.from(h)))
      continue;
    for (int v : { m.from(h), m.to(h) })
    {
      m.vertexFaces(v, faces);
      for (int f : faces)
        g.remove(f);
    }
    const int keep = m.to(h);
    m.collapse(h);
    m.vertexFaces(keep, faces);
    for (int f : faces)
      g.insert(m, f);
    ++collapses;
    CHECK_MSG(g.validate(m).empty(), g.validate(m));
  }
  CHECK(collapses > 10);
  check("after collapses");
  g.rebuild(m);
  CHECK(g.validate(m).empty());
  check("after a rebuild with a coarser cell");
  // a vertex moved without an update: the validator says so
  int v = 0;
  while (m.isDeletedVertex(v) || m.isIsolated(v))
    ++v;
  m.setPosition(v, m.position(v) + Vec3(5 * g.cellSize(), 0, 0));
  CHECK(!g.validate(m).empty());
}

int main(int argc, char* argv[])
{
  return testing_ebr::runAll(argc, argv);
}
