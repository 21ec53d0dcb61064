add_executable(ebremesh ebremesh.cxx ebremeshIO.cxx ebremeshFileCheck.cxx ebremeshLegacyVtkCheck.cxx)
target_link_libraries(ebremesh PRIVATE ErrorBoundedRemesh::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::IOLegacy VTK::IOPLY ${CMAKE_DL_LIBS})
install(TARGETS ebremesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# (where ebremesh looks for its STL/OBJ module: the library directory, relative to its own; the
# build tree has the install tree's layout)
file(RELATIVE_PATH ebr_tool_to_libdir "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
target_compile_definitions(ebremesh PRIVATE EBR_TOOL_TO_LIBDIR="${ebr_tool_to_libdir}"
  EBR_GEOMETRY_IO_NAME="$<TARGET_FILE_NAME:ebremeshGeometryIO>")

# STL and OBJ: a module that ebremesh loads (dlopen) only for those files, so that the other
# formats' runs do not load VTK's IOGeometry and its 14 libraries (ebremeshGeometryIO.cxx). It sits
# beside the project's library, where the tool's run path looks.
add_library(ebremeshGeometryIO MODULE ebremeshGeometryIO.cxx)
target_link_libraries(ebremeshGeometryIO PRIVATE VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::IOGeometry)
# (installed, it finds the VTK libraries of its own prefix as the tool does: $ORIGIN is lib/)
set_target_properties(ebremeshGeometryIO PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
  INSTALL_RPATH "$ORIGIN")
add_dependencies(ebremesh ebremeshGeometryIO)
install(TARGETS ebremeshGeometryIO LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
