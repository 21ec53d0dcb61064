# ---- core unit tests (no VTK): the same sources the module compiles, linked on their own ----------
include("${PROJECT_SOURCE_DIR}/Filters/Core/CoreSources.cmake")
list(TRANSFORM ebr_core_source_names PREPEND "${ebr_core_dir}/" OUTPUT_VARIABLE ebr_core_test_sources)
add_library(ebr_core_for_tests STATIC ${ebr_core_test_sources})
target_include_directories(ebr_core_for_tests PUBLIC ${PROJECT_SOURCE_DIR}/Filters/Core)
target_link_libraries(ebr_core_for_tests PUBLIC Eigen3::Eigen Threads::Threads)

foreach(t TestCoreMesh TestCoreRemesh TestCoreParts)
  add_executable(${t} ${t}.cxx)
  target_link_libraries(${t} PRIVATE ebr_core_for_tests)
  add_test(NAME core.${t} COMMAND ${t})
  set_tests_properties(core.${t} PROPERTIES LABELS "core" TIMEOUT 600)
endforeach()

# ---- filter tests (VTK), on the meshes shipped in Testing/Data -----------------------------------
set(ebr_data "${PROJECT_SOURCE_DIR}/Testing/Data")
add_executable(TestErrorBoundedRemesh TestErrorBoundedRemesh.cxx)
target_link_libraries(TestErrorBoundedRemesh PRIVATE ErrorBoundedRemesh::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersVerdict VTK::FiltersSources
  VTK::IOXML VTK::IOPLY)
foreach(m sphere_uv.vtp hemisphere.vtp genus2.vtp cylinder_cad.vtp spot.ply)
  add_test(NAME filter.guarantees.${m} COMMAND TestErrorBoundedRemesh guarantees "${ebr_data}/${m}")
  set_tests_properties(filter.guarantees.${m} PROPERTIES LABELS "filter" TIMEOUT 900)
endforeach()
add_test(NAME filter.guarantees.spot.theta35 COMMAND TestErrorBoundedRemesh guarantees "${ebr_data}/spot.ply" 35)
add_test(NAME filter.deterministic COMMAND TestErrorBoundedRemesh deterministic "${ebr_data}/genus2.vtp")
add_test(NAME filter.badinput COMMAND TestErrorBoundedRemesh badinput "${ebr_data}")
set_tests_properties(filter.guarantees.spot.theta35 filter.deterministic filter.badinput
  PROPERTIES LABELS "filter" TIMEOUT 900)

# ---- robustness (issue 4): bad input, equivariance, data preservation, faults ---------------------
add_executable(TestRobustness TestRobustness.cxx)
target_compile_definitions(TestRobustness PRIVATE "EBR_TEST_DATA_DIR=\"${ebr_data}\"")
target_link_libraries(TestRobustness PRIVATE ErrorBoundedRemesh::Filters Threads::Threads
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersVerdict VTK::FiltersSources
  VTK::IOXML VTK::IOPLY)
foreach(group BadInput Equivariance Arrays Faults)
  string(TOLOWER ${group} name)
  add_test(NAME robust.${name} COMMAND TestRobustness ${group})
  set_tests_properties(robust.${name} PROPERTIES LABELS "robust" TIMEOUT 600)
endforeach()

# ---- the command-line tool ------------------------------------------------------------------------
add_test(NAME cli.ebremesh COMMAND ${CMAKE_COMMAND}
  -DEBREMESH=$<TARGET_FILE:ebremesh> -DDATA=${ebr_data} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
  -P ${CMAKE_CURRENT_SOURCE_DIR}/TestEbremesh.cmake)
set_tests_properties(cli.ebremesh PROPERTIES LABELS "cli" TIMEOUT 600)

# ---- ebremesh's PLY and legacy VTK pre-checks against broken files, VTK's readers on what they accept
add_executable(TestFileCheck TestFileCheck.cxx ${PROJECT_SOURCE_DIR}/Applications/ebremeshFileCheck.cxx
  ${PROJECT_SOURCE_DIR}/Applications/ebremeshLegacyVtkCheck.cxx)
target_include_directories(TestFileCheck PRIVATE ${PROJECT_SOURCE_DIR}/Applications)
target_compile_definitions(TestFileCheck PRIVATE "EBR_TEST_DATA_DIR=\"${ebr_data}\"")
target_link_libraries(TestFileCheck PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOPLY VTK::IOLegacy
  VTK::IOGeometry)
add_test(NAME cli.filecheck COMMAND TestFileCheck WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.filecheck PROPERTIES LABELS "cli" TIMEOUT 600)

# ---- non-manifold input, cut and glued back (generated cases, checked independently) ---------------
add_executable(TestNonManifold TestNonManifold.cxx)
target_link_libraries(TestNonManifold PRIVATE ErrorBoundedRemesh::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::IOXML VTK::IOPLY)
add_test(NAME robust.nonmanifold COMMAND TestNonManifold)
set_tests_properties(robust.nonmanifold PROPERTIES LABELS "robust" TIMEOUT 600)

# ---- no new crossings on CAD parts that cross themselves (the fuzz target's own predicates) --------
add_executable(TestCrossings TestCrossings.cxx)
target_include_directories(TestCrossings PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Fuzz" "${PROJECT_SOURCE_DIR}/Filters/Core")
target_link_libraries(TestCrossings PRIVATE ErrorBoundedRemesh::Filters Eigen3::Eigen
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::IOXML VTK::IOPLY VTK::IOGeometry)
add_test(NAME robust.crossings COMMAND TestCrossings "${ebr_data}")
set_tests_properties(robust.crossings PROPERTIES LABELS "robust" TIMEOUT 600)
ebr_scale_test_timeouts()
