# The plugin: the module ErrorBoundedRemesh::Filters from ../../Filters/vtk.module (the one the VTK mode
# builds too) plus its server-manager XML. XML_DOCUMENTATION OFF: the in-GUI help needs Qt5 Help
# development files, which the Debian ParaView SDK setup does not have.
paraview_add_plugin(ErrorBoundedRemesh
  VERSION "${PROJECT_VERSION}"
  MODULES ErrorBoundedRemesh::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/vtk.module"
  SERVER_MANAGER_XML ErrorBoundedRemesh.xml
  XML_DOCUMENTATION OFF)
