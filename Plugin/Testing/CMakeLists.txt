# ParaView-mode tests (build tree configured with -DBUILD_PARAVIEW_PLUGIN=ON); named ebr.paraview.*.
# Every test passes on its exit code only. The rendering and GUI tests need xvfb-run (package xvfb); without it they are not added.
find_program(EBR_PVPYTHON pvpython REQUIRED)
find_program(EBR_PVBATCH pvbatch REQUIRED)
find_program(EBR_PARAVIEW paraview)
find_program(EBR_XVFB_RUN xvfb-run)

set(ebr_plugin "$<TARGET_FILE:ErrorBoundedRemesh>")
set(ebr_src "${PROJECT_SOURCE_DIR}")

# the proxy's defaults equal the header's, and the XML mirrors the header
add_test(NAME ebr.paraview.properties
  COMMAND "${EBR_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPropertiesMatchHeader.py"
    "${ebr_src}/Filters/vtkErrorBoundedRemesh.h" "${ebr_src}/Plugin/ErrorBoundedRemesh/ErrorBoundedRemesh.xml"
    --plugin "${ebr_plugin}")

# pvpython and pvbatch: load the plugin, run the filter, assert the guarantees on the fetched output
add_test(NAME ebr.paraview.pvpython
  COMMAND "${EBR_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginFilter.py" "${ebr_plugin}")
add_test(NAME ebr.paraview.pvbatch
  COMMAND "${EBR_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginFilter.py" "${ebr_plugin}")

# Examples/ParaView/remesh_pipeline.py with the plugin found through PV_PLUGIN_PATH
add_test(NAME ebr.paraview.example.pipeline
  COMMAND "${EBR_PVPYTHON}" "${ebr_src}/Examples/ParaView/remesh_pipeline.py"
    --output "${CMAKE_CURRENT_BINARY_DIR}/remesh_pipeline.vtp")
set_tests_properties(ebr.paraview.example.pipeline PROPERTIES
  ENVIRONMENT "PV_PLUGIN_PATH=${EBR_PLUGIN_DIR}")

set_tests_properties(ebr.paraview.properties ebr.paraview.pvpython ebr.paraview.pvbatch
  ebr.paraview.example.pipeline PROPERTIES TIMEOUT 300)

# pvbatch on 1, 2 and 4 MPI ranks (Open MPI comes with Debian's ParaView): the surface in pieces,
# one per rank (RedistributeDataSet), remeshed into one watertight surface with the guarantees on
# the whole input; a closed surface, an open one, three components, pieces with ghost layers, and
# the pieces of a source that makes them itself (seam copies that differ in the last bits).
# Any warning of the filter fails the test (a ghost cell remeshed twice is one: "duplicate triangle").
find_program(EBR_MPIEXEC NAMES mpiexec mpirun REQUIRED)
set(ebr_mpi_tests)
foreach(ranks 1 2 4)
  foreach(case closed open components)
    list(APPEND ebr_mpi_tests "${case}.${ranks}")
  endforeach()
endforeach()
list(APPEND ebr_mpi_tests "closed.2.ghosts" "components.4.ghosts" "source.2" "source.4")
foreach(t IN LISTS ebr_mpi_tests)
  string(REPLACE "." ";" parts "${t}")
  list(GET parts 0 case)
  list(GET parts 1 ranks)
  set(extra)
  if(t MATCHES "ghosts$")
    set(extra --ghosts)
  endif()
  add_test(NAME ebr.paraview.mpi.${t}
    COMMAND "${EBR_MPIEXEC}" --allow-run-as-root --oversubscribe -n ${ranks} "${EBR_PVBATCH}"
      "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelPieces.py" "${ebr_plugin}" ${case} --ranks ${ranks} ${extra})
  set_tests_properties(ebr.paraview.mpi.${t} PROPERTIES TIMEOUT 300
    FAIL_REGULAR_EXPRESSION "WARN\\|[^\n]*vtkErrorBoundedRemesh")
endforeach()
# the same through a pvserver on 4 ranks with pvpython as its client (how the GUI uses it)
find_program(EBR_PVSERVER pvserver REQUIRED)
add_test(NAME ebr.paraview.mpi.pvserver.components.4
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/run-pvserver-test.sh" "${EBR_MPIEXEC}" "${EBR_PVSERVER}"
    "${EBR_PVPYTHON}" 4 "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelPieces.py" "${ebr_plugin}" components
    --ranks 4)
set_tests_properties(ebr.paraview.mpi.pvserver.components.4 PROPERTIES TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "WARN\\|[^\n]*vtkErrorBoundedRemesh")

if(EBR_XVFB_RUN)
  set(ebr_xvfb "${CMAKE_CURRENT_SOURCE_DIR}/run-with-xvfb.sh")
  # rendering compared with a baseline image
  add_test(NAME ebr.paraview.render
    COMMAND "${ebr_xvfb}" "${EBR_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginRender.py" "${ebr_plugin}"
      "${CMAKE_CURRENT_SOURCE_DIR}/Baseline/TestPluginRender.png"
      "${CMAKE_CURRENT_BINARY_DIR}/TestPluginRender.png" --threshold 10)
  set_tests_properties(ebr.paraview.render PROPERTIES TIMEOUT 300)
  # GUI: the filter is in Filters > Mesh Processing and Filters > Alphabetical, and applies
  if(EBR_PARAVIEW)
    add_test(NAME ebr.paraview.gui
      COMMAND "${ebr_xvfb}" "${EBR_PARAVIEW}" --dr "--plugin-search-paths=${EBR_PLUGIN_DIR}"
        --plugins=ErrorBoundedRemesh "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/TestPluginGUI.xml" --exit)
    set_tests_properties(ebr.paraview.gui PROPERTIES TIMEOUT 300
      FAIL_REGULAR_EXPRESSION "Success =  false;critical:")
  endif()
  # the render test and the GUI test each start their own X server; keep them apart
  set_tests_properties(ebr.paraview.render PROPERTIES RESOURCE_LOCK ebr_xvfb)
  if(TEST ebr.paraview.gui)
    set_tests_properties(ebr.paraview.gui PROPERTIES RESOURCE_LOCK ebr_xvfb)
  endif()
else()
  message(WARNING "xvfb-run not found: ebr.paraview.render and ebr.paraview.gui are not added")
endif()
