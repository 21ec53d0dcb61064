<?xml version="1.0" ?>
<!-- GUI playback test of the plugin (paraview -dr -plugins=ErrorBoundedRemesh -test-script=this -exit):
     Sources > Alphabetical > Sphere, Apply; Filters > Mesh Processing > Error-Bounded Remesh, Apply;
     then the same filter again from Filters > Alphabetical. Playback fails (and paraview exits non-zero)
     if a menu entry is missing. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="SphereSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Mesh Processing" command="activate" arguments="ErrorBoundedRemesh" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="ErrorBoundedRemesh" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
</pqevents>
