# A stand-alone C++ application that uses an installed ErrorBoundedRemesh.
#   cmake -S Examples/Cxx -B build-example -G Ninja -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-example && build-example/remesh_sphere [input.ply|input.vtp] [output.vtp]
# ErrorBoundedRemeshConfig.cmake finds the VTK it was built against (ParaView's VTK on Debian) unless
# VTK_DIR is given.
cmake_minimum_required(VERSION 3.16)
project(ErrorBoundedRemeshExample LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ErrorBoundedRemesh 0.1 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources IOPLY IOXML)

add_executable(remesh_sphere remesh_sphere.cxx)
target_link_libraries(remesh_sphere PRIVATE ErrorBoundedRemesh::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::IOPLY VTK::IOXML)
vtk_module_autoinit(TARGETS remesh_sphere MODULES ErrorBoundedRemesh::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::IOPLY VTK::IOXML)
