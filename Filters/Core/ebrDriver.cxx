// SPDX-License-Identifier: BSD-3-Clause
//
// The driver: run() calls the phases in order.
#include "ebrDriver.h"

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
  auto t0 = std::chrono::steady_clock::now();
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
  {
    // (more threads than the machine has would only spin against each other: at most its hardware
    // threads, where it tells them)
    const int hardware = static_cast<int>(std::thread::hardware_concurrency());
    int threads = Opt.threads;
    if (threads <= 0)
      threads = std::clamp(hardware, 1, 2);
    threads = std::clamp(threads, 1, std::min(MaxThreads, hardware > 0 ? hardware : MaxThreads));
    Lanes = std::make_unique<TaskLanes>(threads);
    threads = Lanes->lanes(); // (fewer if the system refused a thread)
    S.threads = threads;
    LockQuery = threads > 1;
    Sc.resize(threads);
    Op.resize(threads);
    for (int k = 0; k < threads; ++k)
      Op[k].Lane = k;
  }
  if (!setUp())
    return false;
  auto last = t0;
  auto lap = [&](const char* what) {
    if (!Trace)
      return;
    auto now = std::chrono::steady_clock::now();
    std::fprintf(stderr, "phase %s: %.3f s, certify calls %lld (fail: screen %lld vertex %lld r2i %lld i2r %lld), V %d\n", what,
      std::chrono::duration<double>(now - last).count(), osum(&OpScratch::CertifyCalls), osum(&OpScratch::FailScreen), osum(&OpScratch::FailVertex), osum(&OpScratch::FailR2I), osum(&OpScratch::FailI2R), M.numVertices());
    std::fprintf(stderr, "   angle-pass iterations %lld, rejected for crossing %lld, batches of collapses or relocations %lld (later decisions kept %lld)\n", S.iterations, osum(&OpScratch::FailCrossing), BatchesRun, LaterKept);
    std::fprintf(stderr, "   remesh-to-input bounds %lld, bisections %lld, proven violations %lld, budget exhausted %lld, wedge bounds %lld (certified %lld), prism bounds %lld (certified %lld)\n", isum(&Scratch::RCalls), isum(&Scratch::RSplits), isum(&Scratch::RViol), isum(&Scratch::RExhaust), isum(&Scratch::RFans), isum(&Scratch::RFanWins), isum(&Scratch::RPrisms), isum(&Scratch::RPrismWins));
    std::fprintf(stderr, "   seconds: vertex %.3f screening %.3f bounds and crossings (tasks) %.3f\n", osec(0), osec(1), osec(2));
    std::fprintf(stderr, "   input-to-remesh quick %lld, bounds %lld, bisections %lld, entries %lld exact %lld, wedge bounds %lld (certified %lld), local %lld\n", isum(&Scratch::IQuick), isum(&Scratch::ICalls), isum(&Scratch::ISplits), isum(&Scratch::IEntries), isum(&Scratch::IExact), isum(&Scratch::IFans), isum(&Scratch::IFanWins), isum(&Scratch::ILocal));
    last = now;
  };
  lap("setup");
  if (Opt.initialSimplification)
  {
    ProgressLo = 0.0;
    ProgressHi = 0.4;
    simplify();
  }
  lap("simplify");
  // What the angle pass starts from, to return if it ends below the smallest angle it started with
  // (with a tiny bound the splits can leave smaller angles than they meant to remove: a
  // tetrahedron at 45 degrees and delta 1e-9 went from 35.3 to 30 degrees, found by the fuzzer).
  // The whole state extract() reads; small after the simplification.
  struct Start
  {
    Mesh Mesh_;
    std::vector<double> FErr_, InErr_;
    std::vector<VInfo> VI_;
    // (the witness lists flat, one input face's after the other's: one copy of the data instead of
    // an allocation per input face, which was most of the snapshot's time; rebuilt only to restore)
    std::vector<size_t> WitStart_;
    std::vector<int> Wit_;
    double MinAngle = 180;
  };
  std::unique_ptr<Start> start;
  if (!Aborted)
  {
    start = std::make_unique<Start>();
    start->Mesh_ = M;
    start->FErr_ = FErr;
    start->InErr_ = InErr;
    start->VI_ = VI;
    size_t total = 0;
    for (const auto& w : InWit)
      total += w.size();
    start->WitStart_.reserve(InWit.size() + 1);
    start->Wit_.reserve(total);
    for (const auto& w : InWit)
    {
      start->WitStart_.push_back(start->Wit_.size());
      start->Wit_.insert(start->Wit_.end(), w.begin(), w.end());
    }
    start->WitStart_.push_back(start->Wit_.size());
    start->MinAngle = meshMinAngle();
  }
  if (!Aborted)
  {
    ProgressLo = 0.4;
    ProgressHi = 0.85;
    anglePass();
  }
  lap("angle");
  if (!Aborted)
    finishingPasses(0.85, 1.0);
  lap("final");
  extract();
  lap("extract");
  // Escalation: where faces are left below theta and the split depth refused a split, the angle pass
  // runs again with 4 more generations allowed, fresh treatment counts and a budget of new vertices
  // (on the CAD corners of fandisk or max planck a sliver can need one or two more levels than
  // elsewhere). At most EscalationRounds rounds, each a terminating angle pass. The result is kept
  // only if its smallest angle is larger; otherwise the mesh from before is returned.
  if (!Aborted && !S.reachedMinAngle && S.hitRefinementDepth && !S.hitVertexCap && !S.hitOperationCap)
  {
    const Result before = Res;
    const int start = M.numVertices();
    RoundMaxV = start + std::max(200, start / 4);
    ProgressLo = ProgressHi = 1.0; // (the progress stays at its end; the callback can still abort)
    for (int round = 0; round < EscalationRounds && !Aborted && anyFaceBelowTheta() &&
         M.numVertices() < RoundMaxV && !S.hitOperationCap;
         ++round)
    {
      MaxGeneration += 4;
      std::fill(Treated.begin(), Treated.end(), 0);
      anglePass();
    }
    if (!Aborted)
      finishingPasses(1.0, 1.0);
    S.facesBelowMinAngle = 0;
    extract();
    lap("escalation");
    if (Aborted || !(S.outputMinAngle > before.stats.outputMinAngle))
    {
      Res = before;
      S.aborted = Aborted; // an abort during the escalation is still reported (found by the fuzzer)
    }
  }
  if (start && !Aborted && !S.reachedMinAngle && S.outputMinAngle < start->MinAngle - 1e-9)
  {
    std::ostringstream w;
    w << "the angle pass ended at " << S.outputMinAngle << " degrees, below the " << start->MinAngle
      << " it started from: the output is the mesh it started from";
    M = std::move(start->Mesh_);
    FErr = std::move(start->FErr_);
    InErr = std::move(start->InErr_);
    VI = std::move(start->VI_);
    InWit.assign(start->WitStart_.size() - 1, {});
    for (size_t t = 0; t + 1 < start->WitStart_.size(); ++t)
      InWit[t].assign(start->Wit_.begin() + start->WitStart_[t], start->Wit_.begin() + start->WitStart_[t + 1]);
    S.facesBelowMinAngle = 0;
    extract();
    S.keptStart = true;
    Res.warnings.push_back(w.str());
  }
  if (S.hitVertexCap)
    Res.warnings.push_back("the vertex cap stopped some splits (Options::maxVertices)");
  if (S.hitOperationCap)
    Res.warnings.push_back("the operation cap ended the angle pass (Options::maxOperations)");
  if (S.hitTreatmentCap)
    Res.warnings.push_back("some faces were left after 16 treatments that other operators undid");
  if (S.hitRefinementDepth)
    Res.warnings.push_back("some splits were refused: local refinement reached its depth limit");
  if (S.hitPrecisionLimit)
    Res.warnings.push_back("some splits were refused: the coordinates are too far from the origin "
                           "for the error bound (their rounding is not negligible); translate the "
                           "surface towards the origin");
  if (!S.reachedMinAngle && !Aborted)
  {
    std::ostringstream w;
    w << S.facesBelowMinAngle << " face(s) keep an angle below " << Theta
      << " degrees (achieved minimum " << S.outputMinAngle
      << "): no operator could improve them within the error bound";
    Res.warnings.push_back(w.str());
  }
  if (Aborted)
    Res.warnings.push_back("aborted: the output is the valid mesh reached so far");
  S.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}
} // namespace detail
} // namespace ebr
