# cmake -DBUILD_DIR= -DPREFIX= -DSITE= -DLIBDIR= -DBINDIR= -DINCLUDEDIR= -P InstallAndCheck.cmake
# Installs BUILD_DIR into a fresh PREFIX and checks that every packaged piece is there.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
set(expected
  "${LIBDIR}/libvtkErrorBoundedRemeshFilters.so"
  "${INCLUDEDIR}/ErrorBoundedRemesh/vtkErrorBoundedRemesh.h"
  "${INCLUDEDIR}/ErrorBoundedRemesh/vtkErrorBoundedRemeshFiltersModule.h"
  "${BINDIR}/ebremesh"
  "${LIBDIR}/libebremeshGeometryIO.so"
  "${LIBDIR}/cmake/ErrorBoundedRemesh/ErrorBoundedRemeshConfig.cmake"
  "${LIBDIR}/cmake/ErrorBoundedRemesh/ErrorBoundedRemeshConfigVersion.cmake"
  "${LIBDIR}/cmake/ErrorBoundedRemesh/ErrorBoundedRemesh-targets.cmake"
  "${SITE}/errorboundedremesh/__init__.py")
set(missing)
foreach(f IN LISTS expected)
  if(NOT EXISTS "${PREFIX}/${f}")
    list(APPEND missing "${f}")
  endif()
endforeach()
file(GLOB pymod "${PREFIX}/${SITE}/errorboundedremesh/vtkErrorBoundedRemeshFilters*.so")
if(NOT pymod)
  list(APPEND missing "${SITE}/errorboundedremesh/vtkErrorBoundedRemeshFilters*.so")
endif()
# The private core headers must not be installed.
file(GLOB_RECURSE private_headers "${PREFIX}/${INCLUDEDIR}/ebr*.h")
if(missing OR private_headers)
  message(FATAL_ERROR "install tree ${PREFIX}: missing ${missing}; unexpected ${private_headers}")
endif()
message(STATUS "install tree ${PREFIX} complete")
