# Under the sanitizers the slowest tests run some twenty times slower (core.TestCoreRemesh: 23 s
# here, 523 s instrumented), closer to their TIMEOUT than a slower machine allows: there each
# directory's timeouts are scaled by ten (they only guard against hangs). Called at the end of
# each test directory's CMakeLists (directory-scoped: CMake 3.25 has no DIRECTORY option here).
function(ebr_scale_test_timeouts)
  if(NOT EBR_SANITIZE)
    return()
  endif()
  get_directory_property(tests TESTS)
  foreach(t IN LISTS tests)
    get_test_property(${t} TIMEOUT timeout)
    if(timeout)
      math(EXPR timeout "${timeout} * 10")
      set_tests_properties(${t} PROPERTIES TIMEOUT ${timeout})
    endif()
  endforeach()
endfunction()

add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Fuzz) # replays the fuzz corpus with the normal compiler (the fuzzer: EBR_BUILD_FUZZER)
add_subdirectory(Soak) # label "soak": not part of the default run (scripts/run-soak.sh)
if(EBR_SANITIZE)
  add_subdirectory(Sanitizers) # planted bugs the sanitizers must report
endif()
