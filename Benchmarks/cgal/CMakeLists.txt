# The benchmark-only driver of CGAL's isotropic remeshing (Benchmarks/versus_cgal.py builds it):
# what a user would pick instead of ebremesh. A project of its own: neither the library nor the
# tool depends on CGAL. Debian: apt-get install libcgal-dev.
cmake_minimum_required(VERSION 3.16)
project(ebr_cgal_isotropic CXX)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(CGAL REQUIRED)
add_executable(cgal_isotropic cgal_isotropic.cxx)
target_link_libraries(cgal_isotropic PRIVATE CGAL::CGAL)
