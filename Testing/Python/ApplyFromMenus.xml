<?xml version="1.0" ?>
<!-- A QtTesting event script for the paraview GUI, played by TestParaViewGUI.py: Sample Shape
     from Sources > Alphabetical, Virtual Scanner from Filters > Alphabetical, Iterative
     Consolidation from Filters > Point Cloud Consolidation, each applied with the properties
     panel's Apply button. A missing menu entry or widget makes paraview exit non-zero. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="SampleShapeSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="VirtualScanner" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Point Cloud Consolidation" command="activate" arguments="IterativeConsolidation" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
</pqevents>
