add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Fuzz) # replays the fuzz corpus with the normal compiler (the fuzzer: EBR_BUILD_FUZZER)
add_subdirectory(Soak) # label "soak": not part of the default run (scripts/run-soak.sh)
if(EBR_SANITIZE)
  add_subdirectory(Sanitizers) # planted bugs the sanitizers must report
endif()
