# Soak test (TestSoak.cxx): the same shipped mesh remeshed many times in one process, memory must not
# grow after a warm-up. Built with the rest (so it keeps compiling) but labelled "soak", which the
# default run excludes (scripts/run-tests.sh passes -LE soak); scripts/run-soak.sh runs it.
add_executable(TestSoak TestSoak.cxx)
target_link_libraries(TestSoak PRIVATE ErrorBoundedRemesh::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOPLY)
set(EBR_SOAK_MESH "${PROJECT_SOURCE_DIR}/Testing/Data/sphere_uv.vtp" CACHE FILEPATH "Mesh of the soak test")
set(EBR_SOAK_ITERATIONS 60 CACHE STRING "Iterations of the soak test (two filter runs each)")
add_test(NAME soak.memory COMMAND TestSoak "${EBR_SOAK_MESH}" ${EBR_SOAK_ITERATIONS} 10)
set_tests_properties(soak.memory PROPERTIES LABELS "soak" TIMEOUT 3600)
