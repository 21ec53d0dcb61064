cmake_minimum_required(VERSION 3.16)
project(ErrorBoundedRemesh VERSION 0.1.0 LANGUAGES C CXX)

# One source tree, two kinds of build (see README):
#  - VTK mode (default): the VTK module, its Python wrapping, the ebremesh tool, the tests;
#  - ParaView mode (-DBUILD_PARAVIEW_PLUGIN=ON): the same module built into a ParaView plugin.
# One configure cannot do both: VTK_DIR is one cache variable and the VTK:: targets would collide.
option(BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin (ParaView mode) instead of VTK mode" OFF)
option(BUILD_TESTING "Build the tests" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(BUILD_SHARED_LIBS ON)

include(GNUInstallDirs) # before vtk_module_build
include(CTest)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

if(BUILD_PARAVIEW_PLUGIN)
  add_subdirectory(Plugin)
  return()
endif()

# ---- VTK mode ------------------------------------------------------------------------------------
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel
  IOXML IOLegacy IOPLY IOGeometry FiltersCore)
message(STATUS "VTK ${VTK_VERSION} from ${VTK_DIR}")

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES ErrorBoundedRemesh::Filters
  PROVIDES_MODULES ebr_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${ebr_modules}
  INSTALL_EXPORT ErrorBoundedRemesh
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ErrorBoundedRemesh"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/ErrorBoundedRemesh"
  TEST_DIRECTORY_NAME "NONE")

add_subdirectory(Applications)

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
