# The fuzz target of the VTK-free core (FuzzRemesh.cxx; docs/FUZZING.md). Two uses of one source:
#  - EBR_BUILD_FUZZER=ON (its own kind of build, added by the top level without VTK; needs clang):
#    ebr_fuzz_remesh, linked with libFuzzer, AddressSanitizer and UBSan (scripts/run-fuzz.sh);
#  - the normal VTK-mode tree: ebr_fuzz_replay, the same checks with a plain main(), and the test
#    core.fuzz.replay that runs it on the seed corpus and on every reproducer of a fixed crash.
set(ebr_fuzz_inputs "${CMAKE_CURRENT_SOURCE_DIR}/corpus" "${CMAKE_CURRENT_SOURCE_DIR}/regressions")

if(EBR_BUILD_FUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "EBR_BUILD_FUZZER needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # the core only: every source of Filters/Core, nothing of VTK
  file(GLOB ebr_core_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/Filters/Core/*.cxx")
  set(ebr_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_executable(ebr_fuzz_remesh FuzzRemesh.cxx ${ebr_core_sources})
  target_include_directories(ebr_fuzz_remesh PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
  target_link_libraries(ebr_fuzz_remesh PRIVATE Eigen3::Eigen Threads::Threads)
  target_compile_options(ebr_fuzz_remesh PRIVATE ${ebr_sanitizers})
  # Coverage feedback comes from the code under test only: the checks of FuzzRemesh.cxx are
  # sanitized but not coverage-instrumented (their branches are no news about the core, and the
  # comparison tracing made a 2000-face output's checks 20 times slower).
  set_source_files_properties(${ebr_core_sources} PROPERTIES COMPILE_OPTIONS "-fsanitize=fuzzer;-fno-sanitize-coverage=trace-cmp")
  target_link_options(ebr_fuzz_remesh PRIVATE -fsanitize=fuzzer ${ebr_sanitizers})
  return()
endif()

add_executable(ebr_fuzz_replay FuzzRemesh.cxx ReplayMain.cxx)
target_link_libraries(ebr_fuzz_replay PRIVATE ebr_core_for_tests)
add_test(NAME core.fuzz.replay COMMAND ebr_fuzz_replay ${ebr_fuzz_inputs})
set_tests_properties(core.fuzz.replay PROPERTIES LABELS "core" TIMEOUT 600)
