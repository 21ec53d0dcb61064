// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target of the VTK-free core: ebr::remesh() with ebr::BruteForceQuery on small, often
// broken, meshes and random options (FuzzCase.h decodes the bytes). Every run must either be refused
// cleanly, exactly when the input or the options break a precondition (ebrRemesher.h), or succeed
// with an output whose every claim holds when checked independently (FuzzChecks.h):
//  - indices in range and distinct per face, every output point used, coordinates finite, and no
//    degenerate face (angle below 1e-11 degrees) unless the input had one (below 1e-6);
//  - a 2-manifold (own edge and fan counting, and Mesh::fromTriangles + validate()) with the input's
//    Euler characteristic, boundary loops, components and orientability; from a non-manifold input
//    (remeshed: Options::refuseNonManifold stays off), the input's non-manifold edges and points at
//    the same coordinates, its Euler characteristic, boundary pieces and components;
//  - the reported minimum angle (overall and per face) equals the one recomputed here, all angles are
//    >= theta - 1e-9 when the target is reported reached, and facesBelowMinAngle counts them;
//  - the reported error (overall and per face) is <= delta, and a sampled two-sided distance between
//    input and output is <= delta (1 + 1e-6) and <= the reported bound, up to coordinate rounding;
//  - no new crossing: an input without crossing or touching faces gives an output without crossing
//    faces (faces sharing an edge are left out, as the core leaves them to its fold-over test);
//    one with them, an output with at most as many crossing pairs as the input has touching pairs;
//  - aborting through the progress callback is reported, and a second run gives the same output.
// A failed check prints the case and calls abort(), which libFuzzer records as a crash.
// Environment: EBR_FUZZ_VERBOSE=1 prints each case and its outcome; EBR_FUZZ_DUMP=FILE.obj writes the
// input soup (with the options as comments) for ebremesh or a debugger.
#include "FuzzCase.h"
#include "FuzzChecks.h"

#include "ebrMesh.h"
#include "ebrRemesher.h"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace
{
using namespace fuzz;

const Case* Current = nullptr;

[[noreturn]] void fail(const char* fmt, ...)
{
  std::fprintf(stderr, "\nebr fuzz check FAILED: ");
  va_list ap;
  va_start(ap, fmt);
  std::vfprintf(stderr, fmt, ap);
  va_end(ap);
  std::fprintf(stderr, "\ncase: %s\n", Current ? describe(*Current).c_str() : "?");
  std::fflush(stderr);
  std::abort();
}

#define FUZZ_CHECK(cond, ...)                                                                      \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
      fail(__VA_ARGS__);                                                                           \
  } while (0)

void dump(const Case& c, const char* path)
{
  FILE* f = std::fopen(path, "w");
  if (!f)
    return;
  std::fprintf(f, "# %s\n", describe(c).c_str());
  for (const auto& p : c.P)
    std::fprintf(f, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
  for (const auto& t : c.T)
    std::fprintf(f, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
  std::fclose(f);
}

// The bounding-box diagonal of the points the triangles use, computed as the filter does: of the
// case's triangles, or of those handed to the core (after dropRepeatedVertexFaces, whose dropped
// faces may be all that spans the box: the core then rightly finds a diagonal of 0).
double diagonal(const Case& c, const Tris& tris)
{
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const auto& t : tris)
    for (int v : t)
    {
      lo = lo.cwiseMin(c.P[v]);
      hi = hi.cwiseMax(c.P[v]);
    }
  const Vec3 d = hi - lo;
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

// FNV-1a of the output's coordinates and indices: the verbose log shows it so that two builds can be
// compared case by case (a change that should not alter results must leave every digest as it is).
unsigned long long digest(const ebr::Result& r)
{
  unsigned long long h = 1469598103934665603ULL;
  auto add = [&](const void* p, size_t n) {
    for (size_t i = 0; i < n; ++i)
      h = (h ^ static_cast<const unsigned char*>(p)[i]) * 1099511628211ULL;
  };
  for (const auto& p : r.points)
    add(p.data(), 3 * sizeof(double));
  for (const auto& t : r.triangles)
    add(t.data(), 3 * sizeof(int));
  return h;
}

// Is b the output a scaled by 2^shift, bit for bit? Scaling by a power of two is exact, and every
// computation of the core is homogeneous in the coordinates, so a remesh of the scaled input must be
// the scaled remesh (a difference reveals an absolute threshold somewhere); shift 0 is plain determinism.
bool sameScaledOutput(const ebr::Result& a, const ebr::Result& b, int shift)
{
  if (a.ok != b.ok || a.points.size() != b.points.size() || a.triangles != b.triangles)
    return false;
  for (size_t i = 0; i < a.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!(std::ldexp(a.points[i][k], shift) == b.points[i][k]))
        return false;
  const auto &s = a.stats, &t = b.stats;
  return s.outputMinAngle == t.outputMinAngle && std::ldexp(s.maxError, shift) == t.maxError &&
    s.reachedMinAngle == t.reachedMinAngle && s.collapses == t.collapses && s.splits == t.splits &&
    s.flips == t.flips && s.relocations == t.relocations && s.iterations == t.iterations;
}

void checkOutput(const Case& c, const Tris& inT, const Topology& inTopo, const ebr::Result& r,
  double delta, bool abortRequested)
{
  const auto& P = r.points;
  const auto& T = r.triangles;
  const auto& s = r.stats;
  const int np = static_cast<int>(P.size()), nt = static_cast<int>(T.size());

  // 1. structure
  FUZZ_CHECK(r.faceMinAngle.size() == T.size() && r.faceError.size() == T.size(),
    "per-face arrays have %zu and %zu entries for %d faces", r.faceMinAngle.size(), r.faceError.size(), nt);
  FUZZ_CHECK(s.outputFaces == nt && s.outputVertices == np, "stats say %d faces, %d vertices; output has %d, %d",
    s.outputFaces, s.outputVertices, nt, np);
  FUZZ_CHECK(s.inputFaces == static_cast<int>(inT.size()) && s.inputVertices == inTopo.vertices,
    "stats say %d input faces, %d input vertices; the input has %zu, %d", s.inputFaces, s.inputVertices,
    inT.size(), inTopo.vertices);
  std::vector<char> used(np, 0);
  for (int f = 0; f < nt; ++f)
  {
    const auto& t = T[f];
    for (int v : t)
    {
      FUZZ_CHECK(v >= 0 && v < np, "face %d indexes point %d of %d", f, v, np);
      used[v] = 1;
    }
    FUZZ_CHECK(t[0] != t[1] && t[1] != t[2] && t[0] != t[2], "face %d repeats a vertex (%d %d %d)", f, t[0],
      t[1], t[2]);
  }
  for (int v = 0; v < np; ++v)
  {
    FUZZ_CHECK(used[v], "output point %d is used by no face", v);
    FUZZ_CHECK(std::isfinite(P[v][0]) && std::isfinite(P[v][1]) && std::isfinite(P[v][2]),
      "output point %d is not finite", v);
  }

  // 2. topology: a 2-manifold like the input; or, glued, the input's non-manifold edges and points at
  //    their places (the points of a cut do not move) and its Euler characteristic
  const Topology out = analyze(T);
  if (inTopo.manifold)
    FUZZ_CHECK(out.manifold, "the output is not 2-manifold: %s", out.why.c_str());
  else
  {
    auto at = [](const std::vector<Vec3>& Q, int v) { return std::array<double, 3>{ Q[v][0], Q[v][1], Q[v][2] }; };
    auto edgeSet = [&](const std::vector<Vec3>& Q, const Topology& t) {
      std::set<std::pair<std::array<double, 3>, std::array<double, 3>>> e;
      for (const auto& ab : t.nonManifoldEdges)
        e.insert(std::minmax(at(Q, ab.first), at(Q, ab.second)));
      return e;
    };
    auto pointSet = [&](const std::vector<Vec3>& Q, const Topology& t) {
      std::set<std::array<double, 3>> e;
      for (int v : t.nonManifoldVertices)
        e.insert(at(Q, v));
      return e;
    };
    FUZZ_CHECK(out.nonManifoldEdges.size() == inTopo.nonManifoldEdges.size() &&
        edgeSet(P, out) == edgeSet(c.P, inTopo),
      "non-manifold edges %zu -> %zu, or not the input's", inTopo.nonManifoldEdges.size(),
      out.nonManifoldEdges.size());
    // no triangle twice (a face of one sheet repeating another's corners), beyond the input's
    auto repeated = [](Tris t) {
      for (auto& f : t)
        std::sort(f.begin(), f.end());
      std::sort(t.begin(), t.end());
      return static_cast<int>(t.size() - static_cast<size_t>(std::unique(t.begin(), t.end()) - t.begin()));
    };
    FUZZ_CHECK(repeated(T) <= repeated(inT), "%d triangles repeat another's corners (the input: %d)", repeated(T),
      repeated(inT));
    FUZZ_CHECK(out.nonManifoldVertices.size() == inTopo.nonManifoldVertices.size() &&
        pointSet(P, out) == pointSet(c.P, inTopo),
      "non-manifold points %zu -> %zu, or not the input's", inTopo.nonManifoldVertices.size(),
      out.nonManifoldVertices.size());
  }
  FUZZ_CHECK(out.euler() == inTopo.euler(), "Euler characteristic %d -> %d", inTopo.euler(), out.euler());
  FUZZ_CHECK(out.boundaryLoops == inTopo.boundaryLoops, "boundary loops %d -> %d", inTopo.boundaryLoops,
    out.boundaryLoops);
  FUZZ_CHECK(out.components == inTopo.components, "components %d -> %d", inTopo.components, out.components);
  if (inTopo.manifold)
    FUZZ_CHECK(out.orientable == inTopo.orientable, "orientable %d -> %d", int(inTopo.orientable),
      int(out.orientable));
  {
    ebr::Mesh m;
    const auto rep =
      m.fromTriangles(P, T, inTopo.manifold ? ebr::Mesh::NonManifold::Refuse : ebr::Mesh::NonManifold::Cut);
    FUZZ_CHECK(rep.ok, "Mesh::fromTriangles refuses the output: %s", rep.message.c_str());
    const std::string v = m.validate();
    FUZZ_CHECK(v.empty(), "Mesh::validate on the output: %s", v.c_str());
  }

  // 3. angles, recomputed
  const double theta = c.Opt.minAngle;
  double own = 180;
  int surelyBelow = 0, maybeBelow = 0;
  for (int f = 0; f < nt; ++f)
  {
    const double a = faceAngle(P, T[f]);
    FUZZ_CHECK(std::abs(a - r.faceMinAngle[f]) <= 1e-6, "face %d: reported angle %.17g, recomputed %.17g", f,
      r.faceMinAngle[f], a);
    own = std::min(own, a);
    surelyBelow += a < theta - 1e-9 - 1e-7;
    maybeBelow += a < theta - 1e-9 + 1e-7;
  }
  if (nt > 0)
    FUZZ_CHECK(std::abs(own - s.outputMinAngle) <= 1e-6, "reported minimum angle %.17g, recomputed %.17g",
      s.outputMinAngle, own);
  if (s.reachedMinAngle)
    FUZZ_CHECK(own >= theta - 1e-9, "reports reaching %.17g degrees, but an angle is %.17g", theta, own);
  // Non-degenerate faces: operators only make triangles of relative area above 1e-12 (angles above
  // about 6e-11 degrees), and midpoint splits of a face at most halve its smallest angle a few times,
  // so an input without (nearly) degenerate faces cannot give an output with one.
  double inOwn = 180;
  for (const auto& t : inT)
    inOwn = std::min(inOwn, faceAngle(c.P, t));
  if (inOwn >= 1e-6 && nt > 0)
    FUZZ_CHECK(own >= 1e-11, "a degenerate output face (angle %.3g degrees) from an input whose smallest angle is %.3g",
      own, inOwn);
  FUZZ_CHECK(s.facesBelowMinAngle >= surelyBelow && s.facesBelowMinAngle <= maybeBelow,
    "reports %d faces below theta, %d to %d are", s.facesBelowMinAngle, surelyBelow, maybeBelow);
  FUZZ_CHECK(s.reachedMinAngle == (s.facesBelowMinAngle == 0), "reached %d with %d faces below theta",
    int(s.reachedMinAngle), s.facesBelowMinAngle);

  // 4. the error: reported, then sampled both ways on power-of-two scaled copies
  double worstFace = 0;
  for (int f = 0; f < nt; ++f)
  {
    FUZZ_CHECK(r.faceError[f] >= 0 && r.faceError[f] <= delta * (1 + 1e-12),
      "face %d: reported error %.17g, bound %.17g", f, r.faceError[f], delta);
    worstFace = std::max(worstFace, r.faceError[f]);
  }
  FUZZ_CHECK(s.maxError >= 0 && s.maxError <= delta * (1 + 1e-12), "reported error %.17g, bound %.17g",
    s.maxError, delta);
  FUZZ_CHECK(s.maxError == std::max(s.maxErrorRemeshToInput, s.maxErrorInputToRemesh) &&
      s.maxErrorRemeshToInput == worstFace,
    "reported errors disagree: max %.17g, remesh->input %.17g (faces %.17g), input->remesh %.17g", s.maxError,
    s.maxErrorRemeshToInput, worstFace, s.maxErrorInputToRemesh);
  const int e = scaleExponent(c.P, P);
  const auto inS = scaled(c.P, e), outS = scaled(P, e);
  const double deltaS = std::ldexp(delta, -e), boundS = std::ldexp(s.maxError, -e);
  // Distances below the rounding of the coordinates mean nothing: max |coordinate| is < 1 after scaling.
  const double slack = 1e3 * std::numeric_limits<double>::epsilon();
  const double d1 = sampledOneSided(outS, T, inS, inT, 4), d2 = sampledOneSided(inS, inT, outS, T, 4);
  FUZZ_CHECK(d1 <= deltaS * (1 + 1e-6) + slack && d2 <= deltaS * (1 + 1e-6) + slack,
    "sampled distance remesh->input %.6g, input->remesh %.6g of delta (%.17g)", d1 / deltaS, d2 / deltaS, delta);
  FUZZ_CHECK(std::max(d1, d2) <= boundS * (1 + 1e-9) + slack,
    "the certified bound %.17g is below a sampled distance %.17g (scaled by 2^%d)", boundS,
    std::max(d1, d2), -e);

  // 5. no new crossings: a clean input (no two faces meet or come within 1e-6 of its size, but
  //    where they share a vertex or an edge) must give an output without a proper crossing
  double inDiag = 0;
  {
    Vec3 lo = inS[inT[0][0]], hi = lo;
    for (const auto& t : inT)
      for (int v : t)
      {
        lo = lo.cwiseMin(inS[v]);
        hi = hi.cwiseMax(inS[v]);
      }
    inDiag = (hi - lo).norm();
  }
  if (!touchingPairs(inS, inT, 1e-6 * inDiag))
  {
    const int x = crossingPairs(outS, T);
    FUZZ_CHECK(x == 0, "%d crossing face pairs in the output of a clean input", x);
  }
  else if (!touchingPairs(inS, inT, 1e-6 * inDiag, true, 2))
  {
    // an input with contacts: the core never has more contacts than the input (its own count), so
    // the output crosses in at most as many pairs as the input meets (with a far wider tolerance
    // than the core's contact test). Not checked where faces of one edge fold flat onto each other:
    // the core leaves such pairs to its fold-over test and does not count them, and the halves of
    // folded faces, no longer neighbours, can cross (docs/ROBUSTNESS.md, "Not covered").
    const int x = crossingPairs(outS, T), in = touchingPairs(inS, inT, 1e-6 * inDiag, false);
    FUZZ_CHECK(x <= in, "%d crossing face pairs in the output of an input with %d touching pairs", x, in);
  }

  // 6. abort
  FUZZ_CHECK(s.aborted == abortRequested, "aborted %d, but the callback %s asked to", int(s.aborted),
    abortRequested ? "" : "never");
}

void runCase(const Case& c)
{
  Current = &c;
  const bool verbose = std::getenv("EBR_FUZZ_VERBOSE") != nullptr;
  if (const char* path = std::getenv("EBR_FUZZ_DUMP"))
    dump(c, path);
  if (verbose)
    std::fprintf(stderr, "case: %s\n", describe(c).c_str());

  // What must happen, decided independently and in the order the core documents its checks.
  const int np = static_cast<int>(c.P.size());
  bool outOfRange = false;
  for (const auto& t : c.T)
    for (int v : t)
      outOfRange = outOfRange || v < 0 || v >= np;
  Tris tris = c.T;
  if (c.DropRepeated && !outOfRange)
  {
    const size_t before = tris.size();
    Tris kept;
    for (const auto& t : tris)
      if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
        kept.push_back(t);
    const int dropped = ebr::dropRepeatedVertexFaces(tris);
    FUZZ_CHECK(tris == kept && dropped == static_cast<int>(before - kept.size()),
      "dropRepeatedVertexFaces kept %zu faces (said %d dropped), expected %zu", tris.size(), dropped, kept.size());
  }
  bool repeated = false, nonFinite = false;
  if (!outOfRange)
    for (const auto& t : tris)
    {
      repeated = repeated || t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
      for (int v : t)
        nonFinite = nonFinite || !std::isfinite(c.P[v][0]) || !std::isfinite(c.P[v][1]) || !std::isfinite(c.P[v][2]);
    }

  // the documented range of sizes (ebrRemesher.h)
  bool sizeOutOfRange = false;
  if (!outOfRange && !nonFinite && !tris.empty())
  {
    double maxAbs = 0;
    for (const auto& t : tris)
      for (int v : t)
        maxAbs = std::max(maxAbs, c.P[v].cwiseAbs().maxCoeff());
    sizeOutOfRange = maxAbs > ebr::MaxCoordinate || diagonal(c, tris) < ebr::MinDiagonal;
  }

  ebr::Options opt = c.Opt;
  double delta = c.DeltaValue;
  if (!c.Absolute && !outOfRange && !tris.empty())
    delta *= diagonal(c, c.T);
  opt.maxError = delta;
  Topology topo;
  if (!outOfRange && !repeated)
    topo = analyze(tris);
  if (c.VertexCapCode >= 2)
    opt.maxVertices = std::max(1, topo.vertices - 3 + 4 * (c.VertexCapCode - 2));
  int calls = 0;
  bool abortRequested = false, badFraction = false;
  if (c.AbortAfter >= 0)
    opt.progress = [&](double f) {
      badFraction = badFraction || !(f >= 0 && f <= 1);
      if (calls++ < c.AbortAfter)
        return true;
      abortRequested = true;
      return false;
    };
  const bool validOptions = delta > 0 && std::isfinite(delta) && opt.minAngle >= 0 && opt.minAngle < 60;
  enum Expect
  {
    Refuse,
    Empty,
    Remesh
  } expect;
  const char* reason = "";
  if (outOfRange)
    expect = Refuse, reason = "an index out of range";
  else if (tris.empty())
    expect = Empty;
  else if (nonFinite)
    expect = Refuse, reason = "a non-finite coordinate";
  else if (sizeOutOfRange)
    expect = Refuse, reason = "a size out of range";
  else if (!validOptions)
    expect = Refuse, reason = "invalid options";
  else if (repeated)
    expect = Refuse, reason = "a face repeats a vertex";
  else if (!topo.manifold && opt.refuseNonManifold)
    expect = Refuse, reason = "non-manifold input";
  else if (!topo.manifold && [&] {
             Tris k = tris;
             for (auto& t : k)
               std::sort(t.begin(), t.end());
             std::sort(k.begin(), k.end());
             return std::adjacent_find(k.begin(), k.end()) != k.end();
           }())
    expect = Refuse, reason = "a non-manifold input with a triangle twice";
  else
    expect = Remesh;

  ebr::BruteForceQuery query(c.P, tris);
  const ebr::Result r = ebr::remesh(c.P, tris, query, opt);
  if (verbose)
    std::fprintf(stderr, "  expected %s%s%s; got ok=%d '%s', %zu -> %zu faces, min angle %.4g -> %.4g, error %.4g"
      " of %.4g, digest %016llx\n", expect == Refuse ? "refusal: " : expect == Empty ? "empty output" : "remesh",
      reason, "", int(r.ok), r.message.c_str(), tris.size(), r.triangles.size(), r.stats.inputMinAngle,
      r.stats.outputMinAngle, r.stats.maxError, delta, digest(r));
  FUZZ_CHECK(!badFraction, "the progress callback got a fraction outside [0, 1]");
  switch (expect)
  {
    case Refuse:
      FUZZ_CHECK(!r.ok, "accepted an input with %s", reason);
      FUZZ_CHECK(!r.message.empty(), "refused without a message (%s)", reason);
      FUZZ_CHECK(r.points.empty() && r.triangles.empty(), "refused (%s) but returned %zu triangles", reason,
        r.triangles.size());
      return;
    case Empty:
      FUZZ_CHECK(r.ok && r.points.empty() && r.triangles.empty() && r.stats.reachedMinAngle,
        "an empty input gave ok=%d, %zu triangles: %s", int(r.ok), r.triangles.size(), r.message.c_str());
      return;
    case Remesh:
      FUZZ_CHECK(r.ok, "refused a valid input (%d vertices, %d faces, %smanifold): %s", topo.vertices, topo.faces,
        topo.manifold ? "" : "non-", r.message.c_str());
      break;
  }
  checkOutput(c, tris, topo, r, delta, abortRequested);
  if (c.Twice)
  {
    std::vector<Vec3> P2;
    bool inRange = true;
    for (const auto& p : c.P)
    {
      P2.emplace_back(std::ldexp(p[0], c.TwiceShift), std::ldexp(p[1], c.TwiceShift), std::ldexp(p[2], c.TwiceShift));
      for (int k = 0; k < 3; ++k)
        inRange = inRange && std::ldexp(P2.back()[k], -c.TwiceShift) == p[k]; // no overflow, no subnormals
    }
    double maxAbs = 0;
    for (const auto& t : tris)
      for (int v : t)
        maxAbs = std::max(maxAbs, P2[v].cwiseAbs().maxCoeff());
    inRange = inRange && maxAbs <= ebr::MaxCoordinate && std::ldexp(diagonal(c, tris), c.TwiceShift) >= ebr::MinDiagonal;
    // the bound scales exactly too (a subnormal bound scaled down rounds, or becomes 0 and is refused)
    inRange = inRange && std::ldexp(std::ldexp(opt.maxError, c.TwiceShift), -c.TwiceShift) == opt.maxError;
    if (inRange)
    {
      calls = 0;
      abortRequested = false;
      ebr::Options opt2 = opt;
      opt2.maxError = std::ldexp(opt.maxError, c.TwiceShift);
      opt2.threads = 3 - opt.threads; // (1 <-> 2: the output must not depend on it)
      ebr::BruteForceQuery query2(P2, tris);
      const ebr::Result again = ebr::remesh(P2, tris, query2, opt2);
      FUZZ_CHECK(sameScaledOutput(r, again, c.TwiceShift),
        "a second run on the input scaled by 2^%d, on %d thread(s), gave another output (%zu vs %zu faces, angle %.17g vs %.17g)",
        c.TwiceShift, opt2.threads, r.triangles.size(), again.triangles.size(), r.stats.outputMinAngle, again.stats.outputMinAngle);
    }
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const fuzz::Case c = fuzz::decode(data, size);
  runCase(c);
  Current = nullptr;
  return 0;
}
