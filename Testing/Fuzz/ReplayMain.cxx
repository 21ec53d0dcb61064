// SPDX-License-Identifier: BSD-3-Clause
// Runs the fuzz target on given files and directories (every regular file in them, sorted by name),
// without libFuzzer: the normal build compiles it with the normal compiler so that the seed corpus and
// every reproducer of a fixed crash are replayed by ctest. A failed check aborts, as under libFuzzer.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char* argv[])
{
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i)
  {
    const fs::path p(argv[i]);
    if (fs::is_directory(p))
    {
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file() && e.path().filename().string()[0] != '.')
          files.push_back(e.path());
    }
    else
      files.push_back(p);
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
  {
    std::fprintf(stderr, "usage: %s FILE_OR_DIRECTORY...\n(no input found)\n", argv[0]);
    return 2;
  }
  for (const auto& f : files)
  {
    std::ifstream in(f, std::ios::binary);
    if (!in)
    {
      std::fprintf(stderr, "cannot read %s\n", f.c_str());
      return 2;
    }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::printf("%s (%zu bytes)\n", f.c_str(), bytes.size());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("%zu inputs, all checks passed\n", files.size());
  return 0;
}
