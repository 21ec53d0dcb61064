// SPDX-License-Identifier: BSD-3-Clause
// Soak test: remesh one mesh many times in one process with vtkErrorBoundedRemesh and check that memory
// does not grow once warmed up. Each iteration runs the filter twice: a filter kept across iterations
// (re-executed after Modified()) and a new filter that is destroyed afterwards, so leaks of a
// re-execution and of a filter's life both accumulate. After each iteration it prints the heap in use
// (glibc mallinfo2: arena plus mmapped blocks) and the resident set size (VmRSS of /proc/self/status).
//
//   TestSoak MESH [ITERATIONS=60] [WARMUP=10] [MAX_HEAP_GROWTH_KIB=16] [MAX_RSS_GROWTH_KIB=2048]
//            [THREADS=1]
//
// The heap settles after about ten iterations (allocator bins and VTK's first-use caches fill; measured:
// +7.5 KiB over iterations 0..10, then within +-100 bytes for 300 iterations).
// Fails if, between the end of the warm-up and the last iteration, the heap in use grows by more than
// MAX_HEAP_GROWTH_KIB or the resident set by more than MAX_RSS_GROWTH_KIB, or if the heap grew in more
// than three quarters of the post-warm-up iterations (a slow steady leak below the threshold), or if a
// run's output differs from the first run's (the filter is deterministic).
// THREADS is the filters' NumberOfThreads. It is 1 by default because the core starts its helper
// threads anew in every run, and glibc's per-thread arenas and caches then keep filling for
// hundreds of runs: with 2 on sphere_uv, +55 KiB of heap in use by iteration 300 and +10 KiB over
// the next 500 (+124 KiB of RSS in all), while valgrind finds nothing lost. That is the allocator's,
// not the filter's, so the default measures the filter alone.
// Not part of the default test run (label "soak"; scripts/run-soak.sh). Meaningless under
// AddressSanitizer, whose allocator mallinfo2 does not see; LeakSanitizer covers leaks there.
#include "vtkErrorBoundedRemesh.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{
long long heapInUse()
{
  const struct mallinfo2 m = mallinfo2();
  return static_cast<long long>(m.uordblks + m.hblkhd);
}

long long rssKiB()
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, 6, "VmRSS:") == 0)
      return std::atoll(line.c_str() + 6);
  return -1;
}

vtkSmartPointer<vtkPolyData> readMesh(const std::string& path)
{
  vtkSmartPointer<vtkPolyData> pd = vtkSmartPointer<vtkPolyData>::New();
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".ply") == 0)
  {
    vtkNew<vtkPLYReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    pd->ShallowCopy(r->GetOutput());
  }
  else
  {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    pd->ShallowCopy(r->GetOutput());
  }
  return pd;
}

struct Outcome
{
  vtkIdType Points = 0, Cells = 0;
  double Angle = 0, Error = 0;
  bool operator==(const Outcome& o) const
  {
    return Points == o.Points && Cells == o.Cells && Angle == o.Angle && Error == o.Error;
  }
};

Outcome outcome(vtkErrorBoundedRemesh* f)
{
  return { f->GetOutput()->GetNumberOfPoints(), f->GetOutput()->GetNumberOfCells(),
    f->GetAchievedMinimumAngle(), f->GetAchievedMaximumError() };
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr,
      "usage: %s MESH [ITERATIONS=60] [WARMUP=10] [MAX_HEAP_GROWTH_KIB=16] [MAX_RSS_GROWTH_KIB=2048]"
      " [THREADS=1]\n",
      argv[0]);
    return 2;
  }
  const int iterations = argc > 2 ? std::atoi(argv[2]) : 60;
  const int warmup = argc > 3 ? std::atoi(argv[3]) : 10;
  const long long maxHeapGrowth = 1024LL * (argc > 4 ? std::atoll(argv[4]) : 16);
  const long long maxRssGrowth = argc > 5 ? std::atoll(argv[5]) : 2048;
  const int threads = argc > 6 ? std::atoi(argv[6]) : 1;
  if (iterations < warmup + 2 || warmup < 1)
  {
    std::fprintf(stderr, "need WARMUP >= 1 and ITERATIONS >= WARMUP + 2\n");
    return 2;
  }
  vtkSmartPointer<vtkPolyData> mesh = readMesh(argv[1]);
  if (mesh->GetNumberOfCells() == 0)
  {
    std::fprintf(stderr, "%s: no cells read\n", argv[1]);
    return 2;
  }
  std::printf("soak: %s, %lld points, %lld cells, %d iterations (2 filter runs each), warm-up %d, %d thread(s)\n",
    argv[1], static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(mesh->GetNumberOfCells()), iterations, warmup, threads);
  std::printf("%5s %14s %12s %10s\n", "iter", "heap bytes", "RSS KiB", "output V");

  vtkNew<vtkErrorBoundedRemesh> kept;
  kept->SetInputData(mesh);
  kept->SetNumberOfThreads(threads);
  // Reserved now: growing them in the loop would itself raise the heap in steps (1, 2, 4 KiB...).
  std::vector<long long> heap, rss;
  heap.reserve(iterations);
  rss.reserve(iterations);
  Outcome first;
  bool same = true;
  for (int i = 0; i < iterations; ++i)
  {
    kept->Modified();
    kept->Update();
    const Outcome a = outcome(kept);
    Outcome b;
    {
      vtkNew<vtkErrorBoundedRemesh> fresh;
      fresh->SetInputData(mesh);
      fresh->SetNumberOfThreads(threads);
      fresh->Update();
      b = outcome(fresh);
    }
    if (i == 0)
      first = a;
    same = same && a == first && b == first;
    heap.push_back(heapInUse());
    rss.push_back(rssKiB());
    std::printf("%5d %14lld %12lld %10lld\n", i, heap.back(), rss.back(), static_cast<long long>(a.Points));
    std::fflush(stdout);
  }
  const size_t w = static_cast<size_t>(warmup - 1), last = heap.size() - 1;
  const long long heapGrowth = heap[last] - heap[w], rssGrowth = rss[last] - rss[w];
  int grew = 0;
  for (size_t i = w + 1; i <= last; ++i)
    grew += heap[i] > heap[i - 1];
  const int steps = static_cast<int>(last - w);
  std::printf("after warm-up (iteration %zu to %zu): heap %+lld bytes (limit %lld), RSS %+lld KiB (limit %lld),"
              " heap grew in %d of %d iterations\n",
    w, last, heapGrowth, maxHeapGrowth, rssGrowth, maxRssGrowth, grew, steps);
  bool ok = true;
  if (heapGrowth > maxHeapGrowth)
    ok = false, std::printf("FAIL: the heap in use grew by %lld bytes\n", heapGrowth);
  if (rssGrowth > maxRssGrowth)
    ok = false, std::printf("FAIL: the resident set grew by %lld KiB\n", rssGrowth);
  if (4 * grew > 3 * steps)
    ok = false, std::printf("FAIL: the heap grew in %d of %d iterations (a steady leak)\n", grew, steps);
  if (!same)
    ok = false, std::printf("FAIL: the outputs of the runs differ\n");
  std::printf("soak: %s\n", ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}
