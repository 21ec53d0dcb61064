cmake_minimum_required(VERSION 3.16)
project(ErrorBoundedRemesh VERSION 0.1.0 LANGUAGES C CXX)

# One source tree, two kinds of build (see README):
#  - VTK mode (default): the VTK module, its Python wrapping, the ebremesh tool, the tests;
#  - ParaView mode (-DBUILD_PARAVIEW_PLUGIN=ON): the same module built into a ParaView plugin.
# One configure cannot do both: VTK_DIR is one cache variable and the VTK:: targets would collide.
option(BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin (ParaView mode) instead of VTK mode" OFF)
option(BUILD_TESTING "Build the tests" ON)
# Tools (docs/FUZZING.md):
#  - EBR_SANITIZE: instrument everything this project compiles with AddressSanitizer (LeakSanitizer
#    included) and UndefinedBehaviorSanitizer; VTK itself is not instrumented
#    (scripts/run-sanitizers.sh);
#  - EBR_BUILD_FUZZER: a third kind of build, only the libFuzzer target of the VTK-free core
#    (needs clang; no VTK; scripts/run-fuzz.sh).
option(EBR_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(EBR_BUILD_FUZZER "Build only the libFuzzer target of the core (clang, no VTK)" OFF)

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
# (the core certifies an operator's bounds on several threads: Options::threads)
find_package(Threads REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

# The geometric predicates (orientations, side tests of the certificates) are written for plain
# IEEE arithmetic: a fused multiply-add contracted into them would make orient3d of a corner of its
# own triangle nonzero and, for triangles of very different sizes, report crossings that are not
# there (a second reader measured it with -march=haswell -ffp-contract=fast). Off for every target,
# so that builds for FMA machines (-march=native, aarch64) decide as this one does.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>)
endif()

if(EBR_SANITIZE)
  # No recovery from undefined behaviour: a report fails the test instead of scrolling by.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(EBR_BUILD_FUZZER)
  add_subdirectory(Testing/Fuzz)
  return()
endif()

if(BUILD_PARAVIEW_PLUGIN)
  add_subdirectory(Plugin)
  return()
endif()

# ---- VTK mode ------------------------------------------------------------------------------------
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel
  IOXML IOLegacy IOPLY IOGeometry FiltersCore FiltersVerdict FiltersSources ParallelCore)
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

if(EBR_SANITIZE)
  # An instrumented shared library needs the sanitizer runtime loaded first, so every program that
  # links it (also through the installed package, e.g. Examples/Cxx) must link the runtime too.
  vtk_module_link_options(ErrorBoundedRemesh::Filters INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(Applications)

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()

# ---- VTK mode: Python wrapping, install rules, package config -----------------------------------
# (packaging; see docs/USAGE-packaging.md). The library, its public header and the ebremesh tool are
# installed by vtk_module_build and Applications/; this block adds the Python package
# `errorboundedremesh` and ErrorBoundedRemeshConfig.cmake so that find_package(ErrorBoundedRemesh)
# gives the target ErrorBoundedRemesh::Filters to C++ applications.
option(EBR_WRAP_PYTHON "Wrap ErrorBoundedRemesh::Filters for Python (package errorboundedremesh)" ON)
set(EBR_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/ErrorBoundedRemesh")
# Installed binaries find the installed library (the Python module sits 4 levels below lib/).
set_property(TARGET ebremesh APPEND PROPERTY INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
if(EBR_WRAP_PYTHON)
  find_package(VTK REQUIRED COMPONENTS Python WrappingPythonCore)
  vtk_module_python_default_destination(EBR_PYTHON_DESTINATION) # lib/python3.11/site-packages
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../../..")
  vtk_module_wrap_python(
    MODULES ErrorBoundedRemesh::Filters
    TARGET ErrorBoundedRemesh::Python
    PYTHON_PACKAGE errorboundedremesh
    MODULE_DESTINATION "${EBR_PYTHON_DESTINATION}"
    CMAKE_DESTINATION "${EBR_CMAKE_DESTINATION}"
    INSTALL_EXPORT ErrorBoundedRemeshPython
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF
    WRAPPED_MODULES ebr_python_wrapped_modules)
  unset(CMAKE_INSTALL_RPATH)
  if(NOT ebr_python_wrapped_modules)
    message(FATAL_ERROR "ErrorBoundedRemesh::Filters was not wrapped for Python")
  endif()
  # vtk_module_wrap_python does not write the package's __init__.py.
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/Python/errorboundedremesh/__init__.py"
    "${CMAKE_BINARY_DIR}/${EBR_PYTHON_DESTINATION}/errorboundedremesh/__init__.py" COPYONLY)
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/Wrapping/Python/errorboundedremesh/__init__.py"
    DESTINATION "${EBR_PYTHON_DESTINATION}/errorboundedremesh" COMPONENT python)
endif()

include(CMakePackageConfigHelpers)
configure_package_config_file("${CMAKE_CURRENT_SOURCE_DIR}/CMake/ErrorBoundedRemeshConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${EBR_CMAKE_DESTINATION}/ErrorBoundedRemeshConfig.cmake"
  INSTALL_DESTINATION "${EBR_CMAKE_DESTINATION}")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/${EBR_CMAKE_DESTINATION}/ErrorBoundedRemeshConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/${EBR_CMAKE_DESTINATION}/ErrorBoundedRemeshConfig.cmake"
  "${CMAKE_BINARY_DIR}/${EBR_CMAKE_DESTINATION}/ErrorBoundedRemeshConfigVersion.cmake"
  DESTINATION "${EBR_CMAKE_DESTINATION}" COMPONENT development)
