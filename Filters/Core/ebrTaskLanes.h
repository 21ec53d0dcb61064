// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrTaskLanes.h
 * @brief The thread lanes that run one certificate's bounds as tasks, and the spin-then-sleep
 *        pause they wait with. Which thread runs a task never changes what it computes.
 */
#ifndef ebrTaskLanes_h
#define ebrTaskLanes_h

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace ebr
{
namespace detail
{
// A pause in a spin loop; after SpinsBeforeYield of them, a yield (a waited-for thread may be
// descheduled: more threads than cores, or another process). 20,000 pauses are about 0.4 ms on
// the project's machine (x86).
constexpr int SpinsBeforeYield = 20000;
inline void cpuRelax(int spins = 0)
{
  if (spins > SpinsBeforeYield)
  {
    std::this_thread::yield();
    return;
  }
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// Tasks of one certify() call on several threads: run(n, task) runs task(j, lane) for j in [0, n),
// each on whichever thread claims it first, the calling thread included (lane 0; helpers are
// lanes 1...). A task returns false to fail the batch; the tasks not started then are skipped.
// Each task writes only its own results, so what a batch computes does not depend on the number
// of threads or on which thread ran which task.
//
// The helpers wait between batches spinning for a while (in the hot loops a batch follows the last
// within tens of microseconds), then asleep on a condition variable. A task is claimed by a
// compare-and-swap on one word that holds the batch's generation, its number of tasks and the next
// index, so a helper still leaving one batch cannot claim a task of the next.
class TaskLanes
{
public:
  // A task: a callable bool(int index, int lane), referred to (not copied) for one run().
  struct Task
  {
    const void* Object;
    bool (*Call)(const void*, int, int);
    bool operator()(int index, int lane) const { return Call(Object, index, lane); }
  };
  // Starts threads - 1 helpers, fewer if the system refuses a thread (lanes() says how many).
  explicit TaskLanes(int threads)
  {
    Helpers.reserve(threads > 1 ? threads - 1 : 0); // (no reallocation below: a thread is not moved)
    for (int lane = 1; lane < threads; ++lane)
    {
      try
      {
        Helpers.emplace_back([this, lane] { helper(lane); });
      }
      catch (const std::system_error&)
      {
        break; // (no thread was started for this lane)
      }
    }
  }
  ~TaskLanes()
  {
    Stop = true;
    {
      std::lock_guard<std::mutex> lock(Mx);
    }
    Cv.notify_all();
    for (auto& t : Helpers)
      t.join();
  }
  TaskLanes(const TaskLanes&) = delete;
  TaskLanes& operator=(const TaskLanes&) = delete;
  int lanes() const { return 1 + static_cast<int>(Helpers.size()); }
  // Whether a task of the batch running now has failed (the others may stop early).
  bool failed() const { return Failed.load(); }
  // True if no task failed. Rethrows (on this thread) what a helper's task threw (a task that
  // would have thrown after another failed may have been skipped: then nothing is thrown).
  template <class F>
  bool run(int n, const F& f)
  {
    const Task task{ &f, [](const void* o, int index, int lane) {
                      return (*static_cast<const F*>(o))(index, lane);
                    } };
    Failed = false;
    if (Helpers.empty() || n < 2 || n >= (1 << 20))
    {
      for (int j = 0; j < n; ++j)
        if (!task(j, 0))
          return false;
      return true;
    }
    Current = &task;
    Done = 0;
    Gen = (Gen + 1) & 0xffffff;
    Word.store(pack(Gen, n, 0));
    if (Sleeping.load() > 0)
    {
      {
        std::lock_guard<std::mutex> lock(Mx);
      }
      Cv.notify_all();
    }
    drain(Gen, 0);
    for (int spins = 0; Done.load() < n; ++spins)
      cpuRelax(spins); // (the last tasks, on helpers)
    Current = nullptr;
    if (Error)
    {
      std::exception_ptr e = Error;
      Error = nullptr;
      std::rethrow_exception(e);
    }
    return !Failed.load();
  }

private:
  static uint64_t pack(uint64_t gen, uint64_t n, uint64_t next) { return (gen << 40) | (n << 20) | next; }
  // Claims and runs tasks of generation `gen` until none is left.
  void drain(uint64_t gen, int lane)
  {
    for (;;)
    {
      uint64_t w = Word.load();
      const uint64_t n = (w >> 20) & 0xfffff, next = w & 0xfffff;
      if ((w >> 40) != gen || next >= n)
        return;
      if (!Word.compare_exchange_weak(w, w + 1))
        continue;
      // (the batch cannot end, nor Current change, before this claimed task is counted done)
      if (!Failed.load())
      {
        try
        {
          if (!(*Current)(static_cast<int>(next), lane))
            Failed = true;
        }
        catch (...)
        {
          std::lock_guard<std::mutex> lock(Mx);
          if (!Error)
            Error = std::current_exception();
          Failed = true;
        }
      }
      Done.fetch_add(1);
    }
  }
  void helper(int lane)
  {
    uint64_t seen = 0;
    for (;;)
    {
      int spins = 0;
      while ((Word.load() >> 40) == seen && !Stop.load())
      {
        if (++spins < SpinsBeforeYield) // (then asleep)
        {
          cpuRelax();
          continue;
        }
        std::unique_lock<std::mutex> lock(Mx);
        ++Sleeping;
        Cv.wait(lock, [&] { return (Word.load() >> 40) != seen || Stop.load(); });
        --Sleeping;
        spins = 0;
      }
      if (Stop.load())
        return;
      seen = Word.load() >> 40;
      drain(seen, lane);
    }
  }
  std::vector<std::thread> Helpers;
  // (the claimed word and the done count on their own cache lines: both threads write them)
  alignas(64) std::atomic<uint64_t> Word{ 0 };
  alignas(64) std::atomic<int> Done{ 0 };
  alignas(64) std::atomic<int> Sleeping{ 0 };
  std::atomic<bool> Failed{ false }, Stop{ false };
  uint64_t Gen = 0;
  const Task* Current = nullptr;
  std::exception_ptr Error;
  std::mutex Mx;
  std::condition_variable Cv;
};
// The tasks of one certify() call of a batch's decision (Remesher's OpScratch::Inline),
// which its lane puts on the Board for the other lane to take some of. Each task writes its own results, as
// with TaskLanes, so who ran which does not change what the call decides.
struct SharedTasks
{
  const void* Object = nullptr;
  bool (*Call)(const void*, int, int) = nullptr;
  int N = 0;
  std::atomic<int> Next{ 0 }, Done{ 0 };
  std::atomic<bool> Failed{ false };
  std::exception_ptr Error; // (the first a task threw; written once, under ErrorLock)
  std::atomic<bool> ErrorLock{ false };
  // Takes and runs tasks until none is left; after a failure the rest are only counted.
  void drain(int lane)
  {
    for (;;)
    {
      const int j = Next.fetch_add(1);
      if (j >= N)
        return;
      if (!Failed.load())
      {
        try
        {
          if (!Call(Object, j, lane))
            Failed = true;
        }
        catch (...)
        {
          if (!ErrorLock.exchange(true))
            Error = std::current_exception();
          Failed = true;
        }
      }
      Done.fetch_add(1);
    }
  }
};
} // namespace detail
} // namespace ebr

#endif
