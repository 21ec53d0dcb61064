// SPDX-License-Identifier: BSD-3-Clause
//
// Phase 4: coarsening and final relocation.
#include "ebrBatches.h"


namespace ebr
{
namespace detail
{
// ================================================================================================
// Phase 4: the angle pass leaves vertices that the bound and theta no longer need (its splits are
// local, and its relocations and flips make room): the coarsening collapses every edge whose
// collapse keeps each angle of the patch above theta (and the guard) within the bound, shortest
// first; the relocation pass then raises angles, which lets a second coarsening remove more; a last
// relocation pass follows, local to what the second coarsening changed. The coarsening changes the
// whole surface, as the simplification does: it runs only with it. Progress goes from lo to hi.
void Remesher::finishingPasses(double lo, double hi)
{
  const bool coarsen = Opt.coarsening && Opt.initialSimplification;
  const double w = hi - lo;
  Survivors.clear();
  if (coarsen && !Aborted)
  {
    ProgressLo = lo;
    ProgressHi = lo + 0.3 * w;
    collapsePass(false);
  }
  if (coarsen && Opt.finalRelocation && !Aborted)
  {
    ProgressLo = lo + 0.3 * w;
    ProgressHi = lo + 0.55 * w;
    finalRelocation(Scope::Everywhere);
    if (!Aborted)
    {
      ProgressLo = lo + 0.55 * w;
      ProgressHi = lo + 0.7 * w;
      Survivors.clear();
      collapsePass(false);
    }
    // the whole mesh was relocated just before: the last pass relocates where the second
    // coarsening changed it (the survivors and their neighbours)
    if (!Aborted)
    {
      ProgressLo = lo + 0.7 * w;
      ProgressHi = hi;
      finalRelocation(Scope::AroundSurvivors);
    }
  }
  else if (Opt.finalRelocation && !Aborted)
  {
    // (after the simplification the whole surface has changed anyway; without it, only where the
    // angle pass changed faces)
    ProgressLo = lo;
    ProgressHi = hi;
    finalRelocation(Opt.initialSimplification ? Scope::Everywhere : Scope::WhereChanged);
  }
}

// Final relocation, smallest incident angle first, when it raises the ring's min angle by at least
// 0.1 degree within the bound, over the vertices of `scope`.
void Remesher::finalRelocation(Scope scope)
{
  std::vector<std::pair<double, int>> order;
  std::vector<char> take;
  const bool local = scope != Scope::Everywhere;
  if (scope == Scope::WhereChanged)
  {
    take = Changed;
    take.resize(Remesh.vertexCapacity(), 0);
  }
  else if (local)
  {
    take.assign(Remesh.vertexCapacity(), 0);
    for (int k : Survivors)
      if (!Remesh.isDeletedVertex(k) && !Remesh.isIsolated(k))
      {
        take[k] = 1;
        Remesh.outgoing(k, TmpOut);
        for (int h : TmpOut)
          take[Remesh.to(h)] = 1;
      }
  }
  for (int v = 0; v < Remesh.vertexCapacity(); ++v)
  {
    if (Remesh.isDeletedVertex(v) || Remesh.isIsolated(v) || Remesh.isLocked(v) || (local && !take[v]))
      continue;
    order.emplace_back(ringMinAngle(v), v);
  }
  std::sort(order.begin(), order.end());
  size_t end = 0; // (the vertices with an angle below 60 degrees)
  while (end < order.size() && order[end].first < 60.0 - 1e-9)
    ++end;
  // Batches (with UseBatches, as collapsePass() makes them): from the first vertex of the order not yet
  // done, the next ones whose footprints (the boxes of their two rings) are apart, at most BatchSize
  // of them among BatchLookahead * BatchSize, are decided against the mesh as it is now (on every lane).
  // Then, in the order, a decision is kept (its vertex done) if the box of what it read meets none
  // of the boxes of what the relocations made before it in the batch changed: then it is the
  // decision that vertex would get after those. A vertex whose decision is not kept is decided
  // again in a later batch. The first decision of a batch is always kept, so every batch marks a
  // vertex done and the pass ends. Without batches, one vertex at a time in the order.
  std::vector<char> done(end, 0);
  size_t first = 0, report = 0;
  while (true)
  {
    while (first < end && done[first])
      ++first;
    if (first >= end)
      break;
    if (first >= report)
    {
      if (!reportProgress(static_cast<double>(first) / order.size()))
        return;
      report = first + 256;
    }
    if (!UseBatches)
    {
      if (relocateForQuality(order[first].second, 0.1))
        ++Statistics.finalRelocations;
      done[first] = 1;
      continue;
    }
    size_t sel[BatchSize];
    int nw = 0, looked = 0;
    for (size_t j = first; j < end && nw < BatchSize && looked < BatchLookahead * BatchSize; ++j)
    {
      if (done[j])
        continue;
      ++looked;
      const int v = order[j].second;
      Box b;
      addTwoRings(v, Invalid, DecideScratch[0], b);
      if (apartFromBatch(b, nw))
      {
        BatchDecision[nw].Read = b;
        sel[nw++] = j;
      }
    }
    Verdict decided[BatchSize] = {};
    if (nw > 1)
      ++BatchesRun;
    auto decide = [&](int k, OpScratch& x) {
      return queryRelocation(order[sel[k]].second, 0.1, x, BatchDecision[k], k > 0);
    };
    decideAll(nw, decided, decide);
    if (Aborted)
      return;
    Wrote.clear();
    for (int k = 0; k < nw; ++k)
    {
      if (!stillHolds(k))
        continue;
      if (k > 0)
        ++LaterKept;
      done[sel[k]] = 1;
      if (decided[k] == Verdict::Accepted)
      {
        Wrote.emplace_back();
        actRelocation(BatchDecision[k], &Wrote.back());
        ++Statistics.finalRelocations;
      }
    }
  }
}
} // namespace detail
} // namespace ebr
