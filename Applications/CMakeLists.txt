add_executable(ebremesh ebremesh.cxx)
target_link_libraries(ebremesh PRIVATE ErrorBoundedRemesh::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy VTK::IOPLY VTK::IOGeometry)
install(TARGETS ebremesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
