// SPDX-License-Identifier: BSD-3-Clause
//
// Certification of a proposal: both directed bounds and the crossing test, as tasks, and the
// commit of a certificate.
#include "ebrDriver.h"

#include <stdexcept>

#include <chrono>

namespace ebr
{
namespace detail
{
void Remesher::addFacesAround(int v, int stamp, std::vector<Cand>& out, OpScratch& x)
{
  Remesh.vertexFaces(v, x.TmpFaces);
  for (int f : x.TmpFaces)
    if (x.FaceStamp[f] != stamp)
    {
      x.FaceStamp[f] = stamp;
      auto fv = Remesh.faceVertices(f);
      out.emplace_back(Remesh.position(fv[0]), Remesh.position(fv[1]), Remesh.position(fv[2]), f);
    }
}

// Fidelity constraint of a proposal: every new triangle and every input face whose certificate
// names a removed or changed face must be certified within delta, and no new triangle may cross
// another face. The steps, cheapest first: the moved vertex, the screening points, then the bounds
// and the crossing test as tasks.
bool Remesher::certify(const Proposal& p, Certificate& c, OpScratch& x, Box* read)
{
  ++x.CertifyCalls;
  x.fit(Remesh.faceCapacity(), Remesh.vertexCapacity(), static_cast<int>(InputTris.size()));
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  auto lap = [&](int k) {
    if (Trace > 0)
    {
      auto t1 = Clock::now();
      x.PhaseSec[k] += std::chrono::duration<double>(t1 - t0).count();
      t0 = t1;
    }
  };
  c.TriBound.assign(p.Tris.size(), std::numeric_limits<double>::quiet_NaN()); // (NaN: not run)
  c.Affected.clear();
  c.AffectedBound.clear();
  // (c.Witnesses keeps its vectors for their storage: prepareInputFaces() sizes it, and every entry
  // of a certificate that succeeds is written)
  if (p.Moved != Invalid)
  {
    c.MovedInfo = queryNear(p.MovedPos, Certs.vertex(p.Moved).F, Invalid, Invalid, true, x.Lane);
    if (c.MovedInfo.D > Delta)
    {
      ++x.FailVertex;
      lap(0);
      return false;
    }
  }
  lap(0);
  if (!passesScreening(p, c, x))
  {
    ++x.FailScreen;
    lap(1);
    return false;
  }
  lap(1);
  collectAffectedInputFaces(p, c, x, read);
  bool crossHit = false;
  const bool ok = runCertificateTasks(p, c, x, crossHit);
  lap(2);
  if (!ok)
    countFailure(c, crossHit, x);
  return ok;
}

// Screening: a point of a new triangle farther than delta from the input disproves the proposal.
// Centroids and edge midpoints find most violations before any certificate is refined.
// An edge away from the moved vertex is an edge of a face the proposal replaces, whose
// certificate already bounds it; an edge at the moved vertex is tested once, though two new
// triangles share it. (Every proposal with a moved vertex, a collapse or a relocation, makes only
// triangles at that vertex.)
bool Remesher::passesScreening(const Proposal& p, const Certificate& c, OpScratch& x) const
{
  const int lane0 = x.Lane; // (the deciding thread's lane: its queries' scratch)
  ++x.ScreenStampNow;
  for (const auto& t : p.Tris)
  {
    const Vec3 a = pos(p, t.V[0]), b = pos(p, t.V[1]), c3 = pos(p, t.V[2]);
    const int ha = cornerInfo(p, c, t.V[0]).F, hb = cornerInfo(p, c, t.V[1]).F, hc = cornerInfo(p, c, t.V[2]).F;
    // (exact where a local answer would reject: local-only screening was measured to reject enough
    // good collapses to cost 45% more vertices on the lion head)
    bool far = queryNear((a + b + c3) / 3.0, ha, hb, hc, true, lane0).D > Delta;
    for (int k = 0; k < 3 && !far; ++k)
    {
      const int u = t.V[k], w = t.V[(k + 1) % 3];
      if (p.Moved != Invalid)
      {
        if (u != p.Moved && w != p.Moved)
          continue;
        const int other = u == p.Moved ? w : u;
        if (x.ScreenStamp[other] == x.ScreenStampNow)
          continue;
        x.ScreenStamp[other] = x.ScreenStampNow;
      }
      far = queryNear(0.5 * (pos(p, u) + pos(p, w)), cornerInfo(p, c, u).F, cornerInfo(p, c, w).F, Invalid, true, lane0).D > Delta;
    }
    if (far)
      return false;
  }
  return true;
}

// The input faces whose witnesses the proposal removes or changes (c.Affected); `read` (if given)
// grows by what their certificates read: those faces and their witnesses.
void Remesher::collectAffectedInputFaces(const Proposal& p, Certificate& c, OpScratch& x, Box* read) const
{
  ++x.InStampNow;
  for (int f : p.OldFaces)
  {
    for (int t : Certs.witnessOf(f))
    {
      if (x.InStamp[t] == x.InStampNow)
        continue;
      if (!Certs.isWitness(t, f))
        continue; // stale back-reference
      x.InStamp[t] = x.InStampNow;
      c.Affected.push_back(t);
    }
  }
  if (read)
  {
    // (what the input-face certificates read: those faces' witnesses)
    for (int t : c.Affected)
    {
      addInputFace(*read, t);
      for (int w : Certs.witnesses(t))
        addFace(*read, w);
    }
  }
}

// What is left are independent bounds and tests: each new triangle against the input (remesh to
// input), each affected input face against the candidates, and the global geometry test (no
// crossing). They run as tasks (TaskLanes, Options::threads); each writes its own slot of the
// certificate, so the decision and the certificate do not depend on the number of threads or on
// which thread ran what. A failed task fails the proposal; the tasks not started then are skipped.
// (A bound is accepted only where it is <= delta: a NaN bound rejects.)
// The input faces' candidates are made by the first task that needs them (the others wait).
// Task order: on one thread the cheap failures first (triangles, input faces, crossing); on
// more, the longest tasks first for the balance (crossing, triangles, input faces, these
// InputFacesPerTask to a task, most being quick).
bool Remesher::runCertificateTasks(const Proposal& p, Certificate& c, OpScratch& x, bool& crossHit)
{
  const int lane0 = x.Lane;
  const int nr = static_cast<int>(p.Tris.size()), na = static_cast<int>(c.Affected.size());
  const int nc = (na + InputFacesPerTask - 1) / InputFacesPerTask, nt = nr + nc + 1;
  const bool oneLane = x.Inline || Lanes->lanes() == 1;
  std::atomic<int> prepared{ 0 }; // 0 not yet, 1 being made, 2 made, 3 failed (threw)
  auto prepare = [&]() {
    int state = prepared.load();
    if (state == 0 && prepared.compare_exchange_strong(state, 1))
    {
      try
      {
        prepareInputFaces(p, c, x);
      }
      catch (...)
      {
        prepared = 3;
        throw;
      }
      prepared = 2;
      return true;
    }
    for (int spins = 0; (state = prepared.load()) == 1; ++spins)
      cpuRelax(spins);
    return state == 2;
  };
  SharedTasks shared; // (an inline decision's tasks, open to the other lane: decideBatch())
  auto task = [&](int j, int lane) {
    const int k = oneLane ? j : (j == 0 ? nt - 1 : j - 1); // (k: the one-lane order)
    if (k < nr)
    {
      const auto& t = p.Tris[k];
      c.TriBound[k] = boundRemeshTriangle(pos(p, t.V[0]), pos(p, t.V[1]), pos(p, t.V[2]),
        cornerInfo(p, c, t.V[0]), cornerInfo(p, c, t.V[1]), cornerInfo(p, c, t.V[2]), Delta, Inf, lane);
      return c.TriBound[k] <= Delta;
    }
    if (k < nr + nc)
    {
      if (!prepare())
        return false;
      const int first = (k - nr) * InputFacesPerTask;
      for (int i = first; i < std::min(na, first + InputFacesPerTask); ++i)
        if ((x.Inline ? shared.Failed.load() : Lanes->failed()) || !certifyInputFace(p, c, i, lane, x))
          return false; // (another task failed meanwhile: so does the batch)
      return true;
    }
    crossHit = crossesOtherFaces(p, x.Cross);
    return !crossHit;
  };
  bool ok = true;
  if (x.Inline)
  {
    // A decision of a batch (decideBatch()): its tasks in the one-lane order, on its lane, and
    // on the other lane too once that one has no decision of its own left.
    shared.N = nt;
    shared.Object = &task;
    shared.Call = [](const void* o, int j, int lane) { return (*static_cast<const decltype(task)*>(o))(j, lane); };
    Board[lane0].store(&shared);
    shared.drain(lane0);
    Board[lane0].store(nullptr);
    for (int spins = 0; Helping[lane0].load() > 0 || shared.Done.load() < nt; ++spins)
      cpuRelax(spins); // (a task the other lane took)
    if (shared.Error)
      std::rethrow_exception(shared.Error);
    ok = !shared.Failed.load();
  }
  else
    ok = Lanes->run(nt, task);
  return ok;
}

// For the trace: the first kind, in the one-lane order, of the tests that ran and failed (on
// several lanes more than one may have).
void Remesher::countFailure(const Certificate& c, bool crossHit, OpScratch& x) const
{
  bool r2i = false, i2r = false;
  for (double b : c.TriBound)
    r2i = r2i || b > Delta;
  for (double b : c.AffectedBound)
    i2r = i2r || b > Delta;
  if (r2i)
    ++x.FailR2I;
  else if (i2r)
    ++x.FailI2R;
  else if (crossHit)
    ++x.FailCrossing;
}

// Input-to-remesh part of certify(), in its first input-face task: the candidates of the affected
// input faces' certificates (CertAll), the new triangles and the unchanged faces around the patch
// first (CertBaseSize of them), then every outside witness. It runs beside the triangle and
// crossing tasks of the same batch: it writes x's FaceStamp, FaceStampNow, RingStamp, TmpFaces,
// CertAll, CertBaseSize and VRow, and in c sorts Affected and sizes AffectedBound and Witnesses,
// none of which those tasks read (the other input-face tasks wait for it).
void Remesher::prepareInputFaces(const Proposal& p, Certificate& c, OpScratch& x)
{
  std::sort(c.Affected.begin(), c.Affected.end());
  // (NaN until a task writes it: the trace's failure count reads it)
  c.AffectedBound.assign(c.Affected.size(), std::numeric_limits<double>::quiet_NaN());
  c.Witnesses.resize(c.Affected.size());
  std::vector<Cand>& all = x.CertAll;
  all.clear();
  for (size_t k = 0; k < p.Tris.size(); ++k)
  {
    const auto& t = p.Tris[k];
    all.emplace_back(pos(p, t.V[0]), pos(p, t.V[1]), pos(p, t.V[2]), newTriangleRef(static_cast<int>(k)));
  }
  ++x.FaceStampNow;
  x.RingStamp = x.FaceStampNow;
  x.OldBox = Box();
  for (int f : p.OldFaces)
  {
    x.FaceStamp[f] = x.RingStamp;
    addFace(x.OldBox, f);
  }
  for (const auto& t : p.Tris)
    for (int v : t.V)
      addFacesAround(v, x.RingStamp, all, x);
  x.CertBaseSize = all.size();
  // one candidate list for all affected faces (the patch and every outside witness), so that the
  // distance rows of their shared corners are computed once (per thread)
  ++x.FaceStampNow;
  for (int u : c.Affected)
    for (int w : Certs.witnesses(u))
      if (x.FaceStamp[w] != x.RingStamp && x.FaceStamp[w] != x.FaceStampNow)
      {
        x.FaceStamp[w] = x.FaceStampNow;
        auto fv = Remesh.faceVertices(w);
        all.emplace_back(Remesh.position(fv[0]), Remesh.position(fv[1]), Remesh.position(fv[2]), w);
      }
  x.VRow = ++VRowCounter;
}

// The certificate of the affected input face c.Affected[i] (a task of certify()).
bool Remesher::certifyInputFace(const Proposal& p, Certificate& c, int i, int lane, OpScratch& x)
{
  const int t = c.Affected[i];
  // Quick certificate: one candidate within the bound of all three corners bounds the whole face
  // (the distance to a triangle is convex). It is the root test of boundInputTriangle without the
  // full distance rows, tried on what replaces the face's witnesses.
  const auto& T = InputTris[t];
  auto covers = [&](const Vec3& A, const Vec3& B, const Vec3& C, int ref) {
    double m = 0;
    for (int j = 0; j < 3; ++j)
    {
      m = std::max(m, distanceToTriangle(InputPoints[T[j]], A, B, C));
      if (m > Delta)
        return false;
    }
    c.AffectedBound[i] = m;
    c.Witnesses[i].assign(1, ref);
    return true;
  };
  for (int w : Certs.witnesses(t))
  {
    if (x.FaceStamp[w] != x.RingStamp)
    {
      auto fv = Remesh.faceVertices(w); // unchanged face away from the patch
      if (covers(Remesh.position(fv[0]), Remesh.position(fv[1]), Remesh.position(fv[2]), w))
      {
        ++BoundScratch[lane].IQuick;
        return true;
      }
      continue;
    }
    for (size_t k = 0; k < x.CertBaseSize; ++k) // the face itself, or the new triangle that keeps its id
    {
      const Cand& b = x.CertAll[k];
      if (b.Ref == w || (isNewTriangleRef(b.Ref) && p.Tris[newTriangleIndex(b.Ref)].Id == w))
      {
        if (covers(b.A, b.B, b.C, b.Ref)) // (once per face: unprepared)
        {
          ++BoundScratch[lane].IQuick;
          return true;
        }
        break;
      }
    }
  }
  // A face with many witnesses is large beside the patch: only its pieces near the replaced faces
  // are bounded again, the others keep the old certificate (boundInputTriangle()'s kept pieces),
  // and with it its witnesses that stay. (Below LocalWitnesses a full bound is cheap, and it
  // forgets witnesses the face no longer needs. At 32 the outputs of the twelve issue-set meshes at
  // theta 30 to 40 are those of full bounds; at 8 about 150 faces of the elephant were bounded
  // locally, and half the outputs took other paths.)
  const bool local = Certs.witnesses(t).size() >= LocalWitnesses;
  bool kept = false;
  const double b = boundInputTriangle(t, x.CertAll, Delta, Inf, c.Witnesses[i], lane, true, x.VRow,
    local ? &x.OldBox : nullptr, &kept);
  c.AffectedBound[i] = b;
  if (b <= Delta && kept)
  {
    ++BoundScratch[lane].ILocal;
    for (int w : Certs.witnesses(t))
      if (std::find(p.OldFaces.begin(), p.OldFaces.end(), w) == p.OldFaces.end())
        c.Witnesses[i].push_back(w);
  }
  return b <= Delta;
}

void Remesher::commit(const Proposal& p, Certificate& c)
{
  for (int f : p.OldFaces)
    Grid.remove(f);
  for (const auto& t : p.Tris)
    Grid.insert(Remesh, t.Id);
  Certs.commit(Remesh, p, c);
  for (const auto& t : p.Tris)
    for (int v : t.V)
      markChanged(v);
  ++Ops;
  if (ValidateEveryOperator)
    validateAfter("an operator's commit");
}
// EBR_VALIDATE: every structure that carries invariants, checked by its own validator.
void Remesher::validateAfter(const char* what) const
{
  std::string m = Remesh.validate();
  if (m.empty())
    m = Certs.validate(Remesh, Delta);
  if (m.empty())
    m = Grid.validate(Remesh);
  if (!m.empty())
    throw std::logic_error(std::string("after ") + what + ": " + m);
}
} // namespace detail
} // namespace ebr
