# Packaging tests of the VTK mode: the Python wrapping (build tree and install tree), the install
# rules and ErrorBoundedRemeshConfig.cmake (a C++ application built against the installed tree), the
# ParaView XML against the header, and Examples/Python/remesh_report.py.
# Tests are named ebr.packaging.*; `ctest -R ebr.packaging` runs them all.
find_package(Python3 REQUIRED COMPONENTS Interpreter) # /usr/bin/python3 via -DPython3_EXECUTABLE
vtk_module_python_default_destination(ebr_site) # lib/python3.11/site-packages, as in the top level

set(ebr_src "${PROJECT_SOURCE_DIR}")
set(ebr_build_site "${CMAKE_BINARY_DIR}/${ebr_site}")
set(ebr_prefix "${CMAKE_CURRENT_BINARY_DIR}/install")
set(ebr_install_site "${ebr_prefix}/${ebr_site}")

# (a) Python from the build tree
add_test(NAME ebr.packaging.python.build
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestErrorBoundedRemeshPython.py" "${ebr_build_site}")
set_tests_properties(ebr.packaging.python.build PROPERTIES
  ENVIRONMENT "PYTHONPATH=${ebr_build_site}" TIMEOUT 300)

# the feature-preserving mode: creases within the bound, corners kept, angles, on generated boxes
add_test(NAME ebr.packaging.python.features
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestFeatures.py" "${ebr_src}/Testing/Data" --seeds 4)
set_tests_properties(ebr.packaging.python.features PROPERTIES
  ENVIRONMENT "PYTHONPATH=${ebr_build_site}" TIMEOUT 300)

# the ParaView XML mirrors the header, and the wrapped class has the header's defaults and clamps
add_test(NAME ebr.packaging.xml_matches_header
  COMMAND "${Python3_EXECUTABLE}" "${ebr_src}/Plugin/Testing/TestPropertiesMatchHeader.py"
    "${ebr_src}/Filters/vtkErrorBoundedRemesh.h" "${ebr_src}/Plugin/ErrorBoundedRemesh/ErrorBoundedRemesh.xml"
    --wrapped)
set_tests_properties(ebr.packaging.xml_matches_header PROPERTIES
  ENVIRONMENT "PYTHONPATH=${ebr_build_site}" TIMEOUT 120)

# (b) install into a fresh prefix inside the build tree and check what is there
add_test(NAME ebr.packaging.install
  COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${ebr_prefix}
    -DSITE=${ebr_site} -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DBINDIR=${CMAKE_INSTALL_BINDIR}
    -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/InstallAndCheck.cmake")
set_tests_properties(ebr.packaging.install PROPERTIES FIXTURES_SETUP ebr_installed TIMEOUT 300)

add_test(NAME ebr.packaging.python.install
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestErrorBoundedRemeshPython.py" "${ebr_install_site}")
set_tests_properties(ebr.packaging.python.install PROPERTIES
  ENVIRONMENT "PYTHONPATH=${ebr_install_site}" FIXTURES_REQUIRED ebr_installed TIMEOUT 300)

# the installed tool finds the installed library (RUNPATH), without LD_LIBRARY_PATH
add_test(NAME ebr.packaging.ebremesh.install COMMAND "${ebr_prefix}/${CMAKE_INSTALL_BINDIR}/ebremesh" --help)
set_tests_properties(ebr.packaging.ebremesh.install PROPERTIES FIXTURES_REQUIRED ebr_installed TIMEOUT 60)
# ... and its STL/OBJ module (loaded on first use, from beside the library; InstalledTool.cmake)
add_test(NAME ebr.packaging.ebremesh.install.geometry_io
  COMMAND "${CMAKE_COMMAND}" -DPREFIX=${ebr_prefix} -DBINDIR=${CMAKE_INSTALL_BINDIR}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DDATA=${ebr_src}/Testing/Data
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/installed-tool -P "${CMAKE_CURRENT_SOURCE_DIR}/InstalledTool.cmake")
set_tests_properties(ebr.packaging.ebremesh.install.geometry_io PROPERTIES FIXTURES_REQUIRED ebr_installed
  TIMEOUT 300)

# (c) Examples/Cxx: configure, build (-j1) and run a C++ app with find_package(ErrorBoundedRemesh)
add_test(NAME ebr.packaging.example.cxx
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${ebr_src}/Examples/Cxx
    -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/example-cxx -DPREFIX=${ebr_prefix}
    -DGENERATOR=${CMAKE_GENERATOR} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/BuildAndRunExample.cmake")
set_tests_properties(ebr.packaging.example.cxx PROPERTIES
  FIXTURES_REQUIRED ebr_installed TIMEOUT 600)

# (d) Examples/Python/remesh_report.py writes the Figure-1-like report
set(ebr_report "${CMAKE_CURRENT_BINARY_DIR}/remesh_report.png")
add_test(NAME ebr.packaging.example.remesh_report
  COMMAND "${CMAKE_COMMAND}" -DOUTPUT=${ebr_report} -DMIN_BYTES=20000
    "-DCOMMAND=${Python3_EXECUTABLE};${ebr_src}/Examples/Python/remesh_report.py;-o;${ebr_report}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunAndCheckPNG.cmake")
set_tests_properties(ebr.packaging.example.remesh_report PROPERTIES
  ENVIRONMENT "PYTHONPATH=${ebr_build_site};MPLBACKEND=Agg" TIMEOUT 300)
# ... and with the feature-preserving mode on a CAD tessellation: the surfaces with their creases
set(ebr_report_features "${CMAKE_CURRENT_BINARY_DIR}/remesh_report_features.png")
add_test(NAME ebr.packaging.example.remesh_report_features
  COMMAND "${CMAKE_COMMAND}" -DOUTPUT=${ebr_report_features} -DMIN_BYTES=40000
    "-DCOMMAND=${Python3_EXECUTABLE};${ebr_src}/Examples/Python/remesh_report.py;${ebr_src}/Testing/Data/cylinder_cad.vtp;--feature-angle;45;-o;${ebr_report_features}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunAndCheckPNG.cmake")
set_tests_properties(ebr.packaging.example.remesh_report_features PROPERTIES
  ENVIRONMENT "PYTHONPATH=${ebr_build_site};MPLBACKEND=Agg" TIMEOUT 300)

# Under EBR_SANITIZE (scripts/run-sanitizers.sh) the wrapped module is instrumented but
# /usr/bin/python3 is not, so AddressSanitizer's runtime must be preloaded into the interpreter (it
# has to come first; the C++ programs link it). LeakSanitizer is off in these processes only: every
# allocation there has the interpreter on its stack, and the interpreter and VTK's Python modules keep
# memory until exit by design, so no suppression could be narrower than "everything". Leaks of our
# code are still checked: the C++ filter and CLI tests drive the same code with LeakSanitizer on.
if(EBR_SANITIZE)
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
    OUTPUT_VARIABLE ebr_asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set_property(TEST ebr.packaging.python.build ebr.packaging.python.features ebr.packaging.xml_matches_header
    ebr.packaging.python.install ebr.packaging.example.remesh_report
    ebr.packaging.example.remesh_report_features
    APPEND PROPERTY ENVIRONMENT_MODIFICATION
    "LD_PRELOAD=set:${ebr_asan_runtime}" "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()
ebr_scale_test_timeouts()
