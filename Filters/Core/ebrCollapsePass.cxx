// SPDX-License-Identifier: BSD-3-Clause
//
// Phase 2 (simplification) and the coarsening of phase 4: collapse passes, shortest edge first.
#include "ebrBatches.h"


namespace ebr
{
namespace detail
{
// ================================================================================================
// Queues
void Remesher::pushFace(int f)
{
  if (Remesh.isDeletedFace(f))
    return;
  if (static_cast<int>(Queued.size()) <= f)
    Queued.resize(Remesh.faceCapacity(), -1);
  if (Queued[f] == Remesh.faceVersion(f))
    return; // already waiting with this version
  double a = faceMinAngle(f);
  if (a < Theta)
  {
    FaceHeap.push({ a, f, Remesh.faceVersion(f) });
    Queued[f] = Remesh.faceVersion(f);
  }
}

void Remesher::pushEdgesAround(int v)
{
  Remesh.vertexFaces(v, TmpFaces);
  for (int f : TmpFaces)
    for (int h : Remesh.faceHalfedges(f))
    {
      int e = Mesh::edge(h);
      if (static_cast<int>(EdgeStamp.size()) <= e)
        EdgeStamp.resize(Remesh.edgeCapacity(), 0);
      double l = (Remesh.position(Remesh.to(h)) - Remesh.position(Remesh.from(h))).norm();
      EdgeHeap.push({ l, e, ++EdgeStamp[e] });
    }
}

bool Remesher::reportProgress(double f)
{
  if (Aborted)
    return false;
  LastFraction = f;
  LastReport = std::chrono::steady_clock::now();
  if (Opt.progress && !Opt.progress(ProgressLo + (ProgressHi - ProgressLo) * std::clamp(f, 0.0, 1.0)))
  {
    Aborted = true;
    Statistics.aborted = true;
    return false;
  }
  return true;
}

bool Remesher::pollAbort()
{
  if (Aborted)
    return false;
  if (!Opt.progress || std::chrono::steady_clock::now() - LastReport < AbortPollInterval)
    return true;
  return reportProgress(LastFraction);
}

// ================================================================================================
// Phase 2: fidelity-only simplification, shortest edge first. An edge is re-queued only when an
// applied collapse changed its neighbourhood (stamps), so each pop either discards a stale entry or
// attempts a collapse, and attempts are bounded by the edges plus, per collapse, three per face
// around the survivor: it terminates.
void Remesher::simplify()
{
  collapsePass(true);
}

// The edge queue of the simplification and of the coarsening: shortest edge first; the edges around
// a survivor are pushed anew (stamped, so older entries of an edge are stale). Terminates: every
// success removes a vertex, and only a success pushes entries.
void Remesher::collapsePass(bool simplifying)
{
  // coarsening quality: every angle of the new patch above theta, and above the simplification's
  // guard where theta is smaller (theta = 0 must not mean needles)
  const double need = std::max(Theta, Opt.simplificationAngleGuard);
  EdgeHeap = MinHeap(); // (an aborted pass leaves entries)
  EdgeStamp.assign(Remesh.edgeCapacity(), 0);
  for (int e = 0; e < Remesh.edgeCapacity(); ++e)
    if (!Remesh.isDeletedEdge(e))
    {
      int h = 2 * e;
      double l = (Remesh.position(Remesh.to(h)) - Remesh.position(Remesh.from(h))).norm();
      EdgeHeap.push({ l, e, EdgeStamp[e] });
    }
  const double total = static_cast<double>(EdgeHeap.size());
  long long pops = 0;
  const double alpha = simplifying ? 0 : need;
  // (a report at the start too: a short pass would otherwise not report at all, and the callback
  // could not stop it)
  if (!reportProgress(0.0))
    return;
  auto stale = [&](const HeapEntry& en) { return Remesh.isDeletedEdge(en.Id) || en.Stamp != EdgeStamp[en.Id]; };
  // The next entry that is not stale (false when none is left, or the progress callback stopped).
  bool stopped = false;
  auto next = [&](HeapEntry& en) {
    while (!EdgeHeap.empty())
    {
      en = EdgeHeap.top();
      EdgeHeap.pop();
      if ((++pops & 255) == 0 && !reportProgress(std::min(1.0, pops / (3.0 * total))))
      {
        stopped = true;
        return false;
      }
      if (!stale(en))
        return true;
    }
    return false;
  };
  auto made = [&](int keep) {
    ++(simplifying ? Statistics.simplifyCollapses : Statistics.coarseningCollapses);
    if (!simplifying)
      Survivors.push_back(keep);
    if (2 * Remesh.numFaces() < Grid.facesAtRebuild())
      Grid.rebuild(Remesh);
    pushEdgesAround(keep);
  };
  // Batches (with UseBatches): the next edges of the queue whose footprints are apart, win[0...nw), at most BatchSize
  // among BatchLookahead * BatchSize, are decided against the mesh as it is now (on every lane, each
  // decision alone on its lane). Then, in that order, a decision is kept if its edge is not stale
  // and the box of what it read (its edge's two rings, every position it tried, the input faces
  // and witnesses its certificates read) meets none of the boxes of what the collapses made
  // before it in the batch changed: then it is the decision that edge would get after those
  // collapses. A decision not kept puts its entry back into the queue, to be decided again in a
  // later batch. So the pass makes, in order, the collapses of one edge at a
  // time over the batches' order of edges (the queue's order but for the edges a batch's
  // collapses push, which wait for the next batch), and its result does not depend on the
  // number of lanes or on which lane decided what. Termination: every batch settles win[0] (its
  // decision is always kept: a collapse, or the edge is dropped), entries go back only as they
  // were (set aside, or decided again), and only a collapse pushes new ones: so every batch
  // either removes a vertex or leaves one entry fewer.
  HeapEntry win[BatchSize];
  while (next(win[0]))
  {
    int nw = 1;
    if (UseBatches)
    {
      // (each edge's footprint, the box of its two rings, is where its decision's box starts)
      BatchDecision[0].Read = Box();
      addTwoRings(Remesh.from(2 * win[0].Id), Remesh.to(2 * win[0].Id), DecideScratch[0], BatchDecision[0].Read);
      int na = 0, looked = 1;
      HeapEntry en;
      while (nw < BatchSize && looked < BatchLookahead * BatchSize && next(en))
      {
        ++looked;
        // (first the box of the edge's one rings, inside that of its two rings: where it meets a
        // footprint already, so does the footprint)
        Box b;
        addOneRings(Remesh.from(2 * en.Id), Remesh.to(2 * en.Id), TmpOut, b);
        bool apart = apartFromBatch(b, nw);
        if (apart)
        {
          addTwoRings(Remesh.from(2 * en.Id), Remesh.to(2 * en.Id), DecideScratch[0], b);
          apart = apartFromBatch(b, nw);
        }
        if (apart)
        {
          win[nw] = en;
          BatchDecision[nw++].Read = b;
        }
        else
          Aside[na++] = en;
      }
      for (int k = 0; k < na; ++k)
        EdgeHeap.push(Aside[k]);
    }
    if (stopped)
      return;
    if (nw == 1)
    {
      const int keep = tryCollapse(2 * win[0].Id, alpha, simplifying);
      if (keep != Invalid)
        made(keep);
      continue;
    }
    Verdict decided[BatchSize] = {};
    ++BatchesRun;
    auto decide = [&](int i, OpScratch& x) {
      return queryCollapse(2 * win[i].Id, alpha, simplifying, x, BatchDecision[i], i > 0);
    };
    decideAll(nw, decided, decide);
    if (Aborted)
      return;
    Wrote.clear();
    for (int i = 0; i < nw; ++i)
    {
      if (stale(win[i]))
        continue; // (an earlier collapse of the batch removed the edge or pushed it anew)
      if (!stillHolds(i))
      {
        EdgeHeap.push(win[i]);
        continue;
      }
      if (i > 0)
        ++LaterKept;
      if (decided[i] == Verdict::Accepted)
      {
        Wrote.emplace_back();
        made(actCollapse(BatchDecision[i], &Wrote.back()));
      }
    }
  }
}
} // namespace detail
} // namespace ebr
