# The module of vtkErrorBoundedRemesh. The VTK-free core (Core/) is compiled into the same library;
# its headers stay private. The same file serves the VTK build and the ParaView plugin build.
include("${CMAKE_CURRENT_SOURCE_DIR}/Core/CoreSources.cmake")
list(TRANSFORM ebr_core_source_names PREPEND "Core/" OUTPUT_VARIABLE ebr_core_sources)
list(TRANSFORM ebr_core_header_names PREPEND "Core/" OUTPUT_VARIABLE ebr_core_headers)

vtk_module_add_module(ErrorBoundedRemesh::Filters
  CLASSES vtkErrorBoundedRemesh
  SOURCES ${ebr_core_sources} vtkErrorBoundedRemeshInput.cxx vtkErrorBoundedRemeshOutput.cxx
    vtkErrorBoundedRemeshPieces.cxx
  PRIVATE_HEADERS ${ebr_core_headers} vtkErrorBoundedRemeshSteps.h)
vtk_module_include(ErrorBoundedRemesh::Filters
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
vtk_module_link(ErrorBoundedRemesh::Filters
  PRIVATE Eigen3::Eigen Threads::Threads)
# In the ParaView plugin, the ranks that wait for rank 0's remeshing (vtkErrorBoundedRemeshPieces.cxx)
# do so in a non-blocking MPI receive instead of a broadcast that spins on a core. Not in VTK mode:
# there VTK::ParallelMPI would make every C++ application that finds this package find MPI too.
if(BUILD_PARAVIEW_PLUGIN AND TARGET VTK::ParallelMPI)
  vtk_module_link(ErrorBoundedRemesh::Filters PRIVATE VTK::ParallelMPI)
  vtk_module_definitions(ErrorBoundedRemesh::Filters PRIVATE EBR_WAIT_IN_MPI_RECEIVE=1)
endif()
# Only the filter class is the library's interface (its export macro): the core's symbols stay
# internal, so its calls between inline helpers bind directly instead of through the PLT.
vtk_module_set_properties(ErrorBoundedRemesh::Filters
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN 1)
# The core is one file per part (Core/CoreSources.cmake), and its hot calls cross those files (the
# distance descent, the bounds, the certificate store). Compiled apart, the elephant ran 2% slower
# than the single file the core once was, with 1% fewer instructions; link-time optimisation did
# not win it back. So the module compiles the core's files as one unit (a unity group), which
# gives the compiler what the single file gave it; the files stay what a reader opens.
set_source_files_properties(${ebr_core_sources} PROPERTIES UNITY_GROUP ebr_core)
vtk_module_set_properties(ErrorBoundedRemesh::Filters
  UNITY_BUILD ON
  UNITY_BUILD_MODE GROUP)
