// SPDX-License-Identifier: BSD-3-Clause
// Planted bugs that the sanitizer build must report (EBR_SANITIZE only): proves that the environment
// scripts/run-sanitizers.sh gives the C++ tests really detects leaks, heap overflows and undefined
// behaviour, so that a green sanitizer run means something. Each mode's test passes only if the
// sanitizer's report appears in the output.
//   SanitizerCanary leak | overflow | undefined
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace
{
// volatile and out of line, so that the optimizer cannot remove the bugs
volatile int Sink = 0;

int leak()
{
  int* p = new int[64];
  p[0] = 1;
  Sink = p[0];
  p = nullptr; // the only pointer is gone
  return 0;
}

int overflow(int n)
{
  int* p = new int[n];
  for (int i = 0; i <= n; ++i) // one past the end
    p[i] = i;
  Sink = p[n / 2];
  delete[] p;
  return 0;
}

int undefined(int big)
{
  int x = big;
  x += big; // signed overflow
  Sink = x;
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 2)
    return 2;
  if (std::strcmp(argv[1], "leak") == 0)
    return leak();
  if (std::strcmp(argv[1], "overflow") == 0)
    return overflow(16 + static_cast<int>(Sink));
  if (std::strcmp(argv[1], "undefined") == 0)
    return undefined(std::numeric_limits<int>::max() - static_cast<int>(Sink));
  return 2;
}
