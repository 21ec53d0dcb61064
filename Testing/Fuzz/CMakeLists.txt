# The fuzz targets (docs/FUZZING.md): the VTK-free core's (FuzzRemesh.cxx) and ebremesh's file
# reading (FuzzFiles.cxx, VTK mode). The core's, two uses of one source:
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

# ebremesh's file reading, on the files of files/ (each one's first byte is its format; a new
# format's seed: make_file_corpus.py): ebr_fuzz_files_replay and the test cli.fuzz.files.replay in
# every VTK-mode tree; with EBR_BUILD_FILE_FUZZER=ON (clang, scripts/run-file-fuzz.sh) also the
# libFuzzer target ebr_fuzz_files, its own code and the tool's reading instrumented (VTK's readers
# are not: a crash in them is found, a silent overread there is not).
set(ebr_file_fuzz_sources FuzzFiles.cxx "${PROJECT_SOURCE_DIR}/Applications/ebremeshIO.cxx"
  "${PROJECT_SOURCE_DIR}/Applications/ebremeshFileCheck.cxx"
  "${PROJECT_SOURCE_DIR}/Applications/ebremeshLegacyVtkCheck.cxx")
file(RELATIVE_PATH ebr_fuzz_to_libdir "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
function(ebr_file_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/Applications")
  target_link_libraries(${name} PRIVATE ErrorBoundedRemesh::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
    VTK::IOXML VTK::IOLegacy VTK::IOPLY ${CMAKE_DL_LIBS})
  target_compile_definitions(${name} PRIVATE EBR_TOOL_TO_LIBDIR="${ebr_fuzz_to_libdir}"
    EBR_GEOMETRY_IO_NAME="$<TARGET_FILE_NAME:ebremeshGeometryIO>")
  add_dependencies(${name} ebremeshGeometryIO)
endfunction()
ebr_file_fuzz_target(ebr_fuzz_files_replay ${ebr_file_fuzz_sources} ReplayMain.cxx)
add_test(NAME cli.fuzz.files.replay COMMAND ebr_fuzz_files_replay "${CMAKE_CURRENT_SOURCE_DIR}/files"
  "${CMAKE_CURRENT_SOURCE_DIR}/file-regressions")
# (VTK's readers in the replay's own process: a reproducer must stay refused by its check, not merely
# be survived by the tool's child process)
set_tests_properties(cli.fuzz.files.replay PROPERTIES LABELS "cli" TIMEOUT 600
  ENVIRONMENT "EBREMESH_READ_IN_PROCESS=1")
option(EBR_BUILD_FILE_FUZZER "Also build the libFuzzer target of ebremesh's file reading (clang)" OFF)
if(EBR_BUILD_FILE_FUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "EBR_BUILD_FILE_FUZZER needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(ebr_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  ebr_file_fuzz_target(ebr_fuzz_files ${ebr_file_fuzz_sources})
  target_compile_options(ebr_fuzz_files PRIVATE -fsanitize=fuzzer ${ebr_sanitizers})
  target_link_options(ebr_fuzz_files PRIVATE -fsanitize=fuzzer ${ebr_sanitizers})
endif()

add_executable(ebr_fuzz_replay FuzzRemesh.cxx ReplayMain.cxx)
target_link_libraries(ebr_fuzz_replay PRIVATE ebr_core_for_tests)
add_test(NAME core.fuzz.replay COMMAND ebr_fuzz_replay ${ebr_fuzz_inputs})
set_tests_properties(core.fuzz.replay PROPERTIES LABELS "core" TIMEOUT 600)
ebr_scale_test_timeouts()
