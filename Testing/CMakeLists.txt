add_subdirectory(Cxx)
add_subdirectory(Python)
if(EBR_SANITIZE)
  add_subdirectory(Sanitizers) # planted bugs the sanitizers must report
endif()
