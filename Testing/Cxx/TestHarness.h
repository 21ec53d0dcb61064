// SPDX-License-Identifier: BSD-3-Clause
// A minimal test harness: CHECK records a failure with file and line and goes on; each test program
// returns non-zero when any check failed and prints "N passed, M failed".
#ifndef TestHarness_h
#define TestHarness_h

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace testing_ebr
{
struct Registry
{
  int Checks = 0, Failures = 0;
  std::vector<std::pair<std::string, std::function<void()>>> Tests;
  static Registry& get()
  {
    static Registry r;
    return r;
  }
};

inline void check(bool ok, const char* expr, const char* file, int line, const std::string& msg = "")
{
  auto& r = Registry::get();
  ++r.Checks;
  if (!ok)
  {
    ++r.Failures;
    std::fprintf(stderr, "%s:%d: CHECK failed: %s %s\n", file, line, expr, msg.c_str());
  }
}

struct AddTest
{
  AddTest(const char* name, std::function<void()> f) { Registry::get().Tests.emplace_back(name, f); }
};

inline int runAll(int argc, char* argv[])
{
  auto& r = Registry::get();
  int passed = 0, failed = 0;
  for (auto& t : r.Tests)
  {
    if (argc > 1 && t.first.find(argv[1]) == std::string::npos)
      continue;
    const int before = r.Failures;
    std::printf("[ RUN  ] %s\n", t.first.c_str());
    std::fflush(stdout);
    t.second();
    const bool ok = r.Failures == before;
    std::printf("[ %s ] %s\n", ok ? " OK " : "FAIL", t.first.c_str());
    (ok ? passed : failed)++;
  }
  std::printf("%d checks, %d failed checks\n", r.Checks, r.Failures);
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
} // namespace testing_ebr

#define EBR_CAT2(a, b) a##b
#define EBR_CAT(a, b) EBR_CAT2(a, b)
#define TEST_CASE(name)                                                                            \
  static void name();                                                                              \
  static testing_ebr::AddTest EBR_CAT(add_, name)(#name, name);                                    \
  static void name()
#define CHECK(expr) testing_ebr::check(static_cast<bool>(expr), #expr, __FILE__, __LINE__)
#define CHECK_MSG(expr, msg) testing_ebr::check(static_cast<bool>(expr), #expr, __FILE__, __LINE__, msg)

#endif
