# The VTK-free core's files, listed once: the module (Filters/CMakeLists.txt), the core's unit tests
# and the fuzz-corpus replay (Testing/Cxx) compile these. ebr_core_dir is this folder.
set(ebr_core_dir "${CMAKE_CURRENT_LIST_DIR}")
set(ebr_core_source_names
  ebrRemesher.cxx
  ebrMesh.cxx
  ebrMeshBuild.cxx
  ebrDriver.cxx
  ebrSetUp.cxx
  ebrDistanceToInput.cxx
  ebrBoundRemeshToInput.cxx
  ebrBoundInputToRemesh.cxx
  ebrCrossingGrid.cxx
  ebrCertificateStore.cxx
  ebrCrossings.cxx
  ebrCertify.cxx
  ebrOperators.cxx
  ebrSplit.cxx
  ebrCollapsePass.cxx
  ebrAnglePass.cxx
  ebrFinishingPasses.cxx
  ebrExtract.cxx)
set(ebr_core_header_names
  ebrRemesher.h
  ebrMesh.h
  ebrGeometry.h
  ebrIntersection.h
  ebrBoundGeometry.h
  ebrProposal.h
  ebrTaskLanes.h
  ebrQueue.h
  ebrCrossingGrid.h
  ebrCertificateStore.h
  ebrBatches.h
  ebrDriver.h)
