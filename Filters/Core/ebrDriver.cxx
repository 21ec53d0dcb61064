// SPDX-License-Identifier: BSD-3-Clause
//
// The driver: run() calls the phases in the order of ebrRemesher.h, each in the file named after it:
//  1. setUp()               ebrSetUp.cxx           the half-edge copy, every input face its own witness
//  2. simplify()            ebrCollapsePass.cxx    fidelity-only collapses, shortest edge first
//  3. anglePass()           ebrAnglePass.cxx       the priority queue of small angles
//  4. finishingPasses()     ebrFinishingPasses.cxx coarsening and final relocation
//  5. extract()             ebrExtract.cxx         the output, its per-face angles and bounds
// then, where theta was not reached, the escalation rounds and the return to the angle pass's start.
#include "ebrDriver.h"

#if defined(__linux__)
#include <sched.h> // sched_getaffinity
#endif

#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

namespace ebr
{
namespace detail
{
bool Remesher::run()
{
  const auto t0 = std::chrono::steady_clock::now();
  if (!checkOptions())
    return false;
  startLanes();
  if (!setUp())
    return false;
  TraceLast = t0;
  tracePhase("setup");
  if (Opt.initialSimplification)
  {
    setProgressRange(0.0, 0.4);
    simplify();
  }
  tracePhase("simplify");
  // (each phase begins with work of its own before its first progress report, a tenth of a
  // second on a large mesh: an abort is asked for first)
  setProgressRange(0.4, 0.85);
  reportProgress(0.0);
  std::unique_ptr<StartOfAnglePass> start;
  if (!Aborted)
    start = snapshotStart();
  if (!Aborted && reportProgress(0.0))
    anglePass();
  tracePhase("angle");
  setProgressRange(0.85, 1.0);
  if (!Aborted && reportProgress(0.0))
    finishingPasses(0.85, 1.0);
  tracePhase("final");
  extract();
  tracePhase("extract");
  if (!Aborted && !Statistics.reachedMinAngle && Statistics.hitRefinementDepth && !Statistics.hitVertexCap &&
    !Statistics.hitOperationCap)
    escalate();
  if (start && !Aborted && !Statistics.reachedMinAngle && Statistics.outputMinAngle < start->MinAngle - 1e-9)
    returnToStart(*start);
  addWarnings();
  Statistics.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

bool Remesher::checkOptions()
{
  if (!(Opt.maxError > 0) || !std::isfinite(Opt.maxError))
  {
    Res.message = "the error bound must be a positive finite distance";
    return false;
  }
  if (!(Opt.minAngle >= 0 && Opt.minAngle < 60))
  {
    Res.message = "the minimal angle must lie in [0, 60) degrees";
    return false;
  }
  Opt.certifyDepth = std::clamp(Opt.certifyDepth, 0, 40);
  if (!(Opt.featureAngle >= 0 && Opt.featureAngle <= 180))
  {
    Res.message = "the feature angle must lie in [0, 180] degrees";
    return false;
  }
  return true;
}

// The processors this process may run on: its CPU affinity where the system tells it (Linux), else
// the hardware threads (0 if unknown). An MPI launcher binds each rank to its cores (Open MPI binds
// to one core per rank by default); two lanes on one core spin against each other, which made the
// bunny on one pvbatch rank 3x slower than the same run unbound.
static int usableProcessors()
{
#if defined(__linux__)
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0)
  {
    const int n = CPU_COUNT(&set);
    if (n > 0)
      return n;
  }
#endif
  return static_cast<int>(std::thread::hardware_concurrency());
}

// The thread lanes and one scratch per lane (Options::threads).
void Remesher::startLanes()
{
  // (more threads than the process has processors would only spin against each other: at most
  // those, where the system tells them)
  const int hardware = usableProcessors();
  int threads = Opt.threads;
  if (threads <= 0)
    threads = std::max(hardware, 1);
  threads = std::clamp(threads, 1, std::min(MaxThreads, hardware > 0 ? hardware : MaxThreads));
  Lanes = std::make_unique<TaskLanes>(threads);
  threads = Lanes->lanes(); // (fewer if the system refused a thread)
  Statistics.threads = threads;
  LockQuery = threads > 1;
  BoundScratch.resize(threads);
  DecideScratch.resize(threads);
  for (int k = 0; k < threads; ++k)
    DecideScratch[k].Lane = k;
}

void Remesher::setProgressRange(double lo, double hi)
{
  ProgressLo = lo;
  ProgressHi = hi;
}

// EBR_TRACE=1: the phase's time and the certificate counters so far, to stderr.
void Remesher::tracePhase(const char* what)
{
  if (!Trace)
    return;
  auto now = std::chrono::steady_clock::now();
  std::fprintf(stderr, "phase %s: %.3f s, certify calls %lld (fail: screen %lld vertex %lld r2i %lld i2r %lld), V %d\n", what,
    std::chrono::duration<double>(now - TraceLast).count(), osum(&OpScratch::CertifyCalls), osum(&OpScratch::FailScreen), osum(&OpScratch::FailVertex), osum(&OpScratch::FailR2I), osum(&OpScratch::FailI2R), Remesh.numVertices());
  std::fprintf(stderr, "   angle-pass iterations %lld, rejected for crossing %lld, batches of collapses or relocations %lld (later decisions kept %lld)\n", Statistics.iterations, osum(&OpScratch::FailCrossing), BatchesRun, LaterKept);
  std::fprintf(stderr, "   remesh-to-input bounds %lld, bisections %lld, proven violations %lld, budget exhausted %lld, wedge bounds %lld (certified %lld), prism bounds %lld (certified %lld)\n", isum(&Scratch::RCalls), isum(&Scratch::RSplits), isum(&Scratch::RViol), isum(&Scratch::RExhaust), isum(&Scratch::RFans), isum(&Scratch::RFanWins), isum(&Scratch::RPrisms), isum(&Scratch::RPrismWins));
  std::fprintf(stderr, "   seconds: vertex %.3f screening %.3f bounds and crossings (tasks) %.3f\n", osec(0), osec(1), osec(2));
  std::fprintf(stderr, "   input-to-remesh quick %lld, bounds %lld, bisections %lld, entries %lld exact %lld, wedge bounds %lld (certified %lld), local %lld\n", isum(&Scratch::IQuick), isum(&Scratch::ICalls), isum(&Scratch::ISplits), isum(&Scratch::IEntries), isum(&Scratch::IExact), isum(&Scratch::IFans), isum(&Scratch::IFanWins), isum(&Scratch::ILocal));
  if (InputContacts.Meets > 0)
  {
    const Contacts now = countContacts();
    std::fprintf(stderr, "   contacts (crossings): input %d (%d), remesh bound %d (%d), remesh now %d (%d)\n",
      InputContacts.Meets, InputContacts.Crossings, RemeshContacts.Meets, RemeshContacts.Crossings, now.Meets,
      now.Crossings);
  }
  TraceLast = now;
}

// What the angle pass starts from, to return if it ends below the smallest angle it started with
// (with a tiny bound the splits can leave smaller angles than they meant to remove: a tetrahedron
// at 45 degrees and delta 1e-9 went from 35.3 to 30 degrees, found by the fuzzer). The whole state
// extract() reads; small after the simplification.
std::unique_ptr<Remesher::StartOfAnglePass> Remesher::snapshotStart() const
{
  auto start = std::make_unique<StartOfAnglePass>();
  start->Surface = Remesh;
  start->Certificates = Certs.snapshot();
  start->MinAngle = meshMinAngle();
  return start;
}

void Remesher::returnToStart(StartOfAnglePass& start)
{
  std::ostringstream w;
  w << "the angle pass ended at " << Statistics.outputMinAngle << " degrees, below the " << start.MinAngle
    << " it started from: the output is the mesh it started from";
  Remesh = std::move(start.Surface);
  Certs.restore(std::move(start.Certificates));
  Statistics.facesBelowMinAngle = 0;
  extract();
  Statistics.keptStart = true;
  Res.warnings.push_back(w.str());
}

// Escalation: where faces are left below theta and the split depth refused a split, the angle pass
// runs again with 4 more generations allowed, fresh treatment counts and a budget of new vertices
// (on the CAD corners of fandisk or max planck a sliver can need one or two more levels than
// elsewhere). At most EscalationRounds rounds, each a terminating angle pass. The result is kept
// only if its smallest angle is larger; otherwise the mesh from before is returned.
void Remesher::escalate()
{
  const Result before = Res;
  const int verticesBefore = Remesh.numVertices();
  RoundMaxV = verticesBefore + std::max(200, verticesBefore / 4);
  setProgressRange(1.0, 1.0); // (the progress stays at its end; the callback can still abort)
  for (int round = 0; round < EscalationRounds && !Aborted && anyFaceBelowTheta() &&
       Remesh.numVertices() < RoundMaxV && !Statistics.hitOperationCap;
       ++round)
  {
    MaxGeneration += 4;
    std::fill(Treated.begin(), Treated.end(), 0);
    anglePass();
  }
  if (!Aborted)
    finishingPasses(1.0, 1.0);
  Statistics.facesBelowMinAngle = 0;
  extract();
  tracePhase("escalation");
  if (Aborted || !(Statistics.outputMinAngle > before.stats.outputMinAngle))
  {
    Res = before;
    Statistics.aborted = Aborted; // an abort during the escalation is still reported (found by the fuzzer)
  }
}

void Remesher::addWarnings()
{
  if (Statistics.hitVertexCap)
    Res.warnings.push_back("the vertex cap stopped some splits (Options::maxVertices)");
  if (Statistics.hitOperationCap)
    Res.warnings.push_back("the operation cap ended the angle pass (Options::maxOperations)");
  if (Statistics.hitTreatmentCap)
    Res.warnings.push_back("some faces were left after 16 treatments that other operators undid");
  if (Statistics.hitRefinementDepth)
    Res.warnings.push_back("some splits were refused: local refinement reached its depth limit");
  if (Statistics.hitPrecisionLimit)
    Res.warnings.push_back("some splits were refused: the coordinates are too far from the origin "
                           "for the error bound (their rounding is not negligible); translate the "
                           "surface towards the origin");
  if (!Statistics.reachedMinAngle && !Aborted)
  {
    std::ostringstream w;
    w << Statistics.facesBelowMinAngle << " face(s) keep an angle below " << Theta
      << " degrees (achieved minimum " << Statistics.outputMinAngle
      << "): no operator could improve them within the error bound";
    Res.warnings.push_back(w.str());
  }
  if (Aborted)
    Res.warnings.push_back("aborted: the output is the valid mesh reached so far");
}
} // namespace detail
} // namespace ebr
