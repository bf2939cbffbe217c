# The ParaView plugin: server-manager XML proxies over the classes of the module.
set(pcc_xmls
  APSSRepulsion.xml
  ConsolidationSelection.xml
  InterpolatoryUpsampling.xml
  IterativeConsolidation.xml
  MeanShiftOutlierRemoval.xml
  OrientedNormalEstimation.xml
  PointCloudQuality.xml
  PointCloudReader.xml
  SampleShapeSource.xml
  VirtualScanner.xml
  WLOPFilter.xml)
paraview_add_plugin(PointCloudConsolidationPlugin
  VERSION "${PROJECT_VERSION}"
  MODULES PointCloudConsolidation
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML ${pcc_xmls})
