# ParaView mode (-DBUILD_PARAVIEW_PLUGIN=ON): build the ErrorBoundedRemesh plugin from the same
# Filters/vtk.module the VTK mode uses (never a second copy of the module).
# Layout as in ParaView's Examples/Plugins/ElevationFilter: this file scans and builds; the plugin
# itself (paraview.plugin, paraview_add_plugin, the server-manager XML) is in ErrorBoundedRemesh/.
# paraview_plugin_build adds the plugin's directory as ${CMAKE_BINARY_DIR}/<its path>, so the plugin
# cannot sit directly in Plugin/ (that binary directory is this one).

# The component list is required: without it ParaView's config asks for Qt5 development files.
find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager WrapClientServer ProcessXML)
message(STATUS "ParaView ${ParaView_VERSION} from ${ParaView_DIR}")

set(EBR_PLUGIN_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ErrorBoundedRemesh/paraview.plugin"
  PROVIDES_PLUGINS ebr_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

paraview_plugin_build(
  PLUGINS ${ebr_plugins}
  TARGET ErrorBoundedRemesh::paraview_plugins
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${EBR_PLUGIN_SUBDIRECTORY}"
  PLUGINS_FILE_NAME "ErrorBoundedRemesh.plugins.xml"
  INSTALL_HEADERS OFF
  ADD_INSTALL_RPATHS ON)

# Where the built plugin is (for the tests and for PV_PLUGIN_PATH / --plugin-search-paths).
set(EBR_PLUGIN_DIR "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${EBR_PLUGIN_SUBDIRECTORY}/ErrorBoundedRemesh")

if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()
