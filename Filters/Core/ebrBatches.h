// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrBatches.h
 * @brief Batches: how the collapse passes, the angle pass and the final relocation decide several
 *        operators at once and still make exactly what one-at-a-time would make.
 *
 * A pass takes from its queue up to BatchSize items (edges, faces or vertices) whose footprints (the
 * boxes of their two rings) are apart, chosen among the next BatchLookahead * BatchSize, and
 * decides each against the mesh as it is now (decideAll(): each decision on one lane, its
 * certificate's tasks shared with the lanes that have nothing left to decide). A decision reads
 * the mesh, which no decision writes, and writes only its own Decision and its lane's scratch, so
 * which lane decides what changes nothing. Then, in the queue's order, a decision is kept only where
 * no box of what the batch's operators made before it (Remesher::Wrote) meets the box of what it
 * read (Decision::Read, grown by every place its queries looked at): then it is the decision it
 * would get after those operators. The others go back to the queue as they were and are decided
 * again in a later batch.
 *
 * Determinism: batches are chosen and kept the same way on one lane as on several (UseBatches does
 * not depend on the lane count), so the operators and their order, hence the output, are the same
 * on any number of threads. The abort is asked for between decisions (pollAbort()); it only
 * stops the run, it never changes a decision. Termination: the first item of a batch is always kept, so every batch
 * settles at least one queue entry, and entries are pushed only by an applied operator.
 */
#ifndef ebrBatches_h
#define ebrBatches_h

#include "ebrDriver.h"

namespace ebr
{
namespace detail
{
// Decides items 0...n-1 of a batch on every lane, each decision alone on its lane (OpScratch
// Inline): a lane takes the next item not taken until none is left, then helps with the
// certificate tasks of the other lanes' decisions until those are done too. decided[i]: Rejected
// or Accepted. (Which lane decides what changes nothing: a decision reads the mesh, which no decision
// writes, and writes its own Decision and its lane's scratch.)
template <class F>
void Remesher::decideBatch(int n, Verdict* decided, const F& decide)
{
  std::atomic<int> taken{ 0 }, deciding{ 0 };
  StopDeciding = false;
  const int lanes = Lanes->lanes();
  Lanes->run(lanes, [&](int, int lane) {
    OpScratch& x = DecideScratch[lane];
    {
      struct InlineScope
      {
        bool& Flag;
        std::atomic<int>& Count;
        ~InlineScope()
        {
          Flag = false;
          Count.fetch_sub(1);
        }
      } scope{ x.Inline, deciding };
      deciding.fetch_add(1);
      x.Inline = true; // (no task batches of its own: every lane is deciding)
      for (int i; !StopDeciding.load(std::memory_order_relaxed) && (i = taken.fetch_add(1)) < n;)
      {
        decided[i] = decide(i, x) ? Verdict::Accepted : Verdict::Rejected;
        if (lane == 0 && !pollAbort()) // (the calling thread: the progress callback is its own)
          StopDeciding = true;
      }
    }
    for (int spins = 0; deciding.load() > 0; ++spins)
    {
      bool helped = false;
      for (int other = 0; other < lanes; ++other)
      {
        if (other == lane)
          continue;
        Helping[other].fetch_add(1);
        if (SharedTasks* b = Board[other].load())
        {
          b->drain(lane);
          helped = true;
        }
        Helping[other].fetch_sub(1);
      }
      if (lane == 0 && !StopDeciding.load(std::memory_order_relaxed) && !pollAbort())
        StopDeciding = true;
      if (!helped)
        cpuRelax(spins);
    }
    return true;
  });
}

// Decides items 0...n-1 of a batch: with several lanes and items by decideBatch(), else in
// order on this thread.
template <class F>
void Remesher::decideAll(int n, Verdict* decided, const F& decide)
{
  if (n > 1 && Lanes->lanes() > 1)
    decideBatch(n, decided, decide);
  else
    for (int i = 0; i < n && (i == 0 || pollAbort()); ++i)
      decided[i] = decide(i, DecideScratch[0]) ? Verdict::Accepted : Verdict::Rejected;
}

} // namespace detail
} // namespace ebr

#endif
