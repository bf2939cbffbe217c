# The `consolidate` command-line tool. PNG rendering is compiled in when VTK's OpenGL2 rendering
# is available (always with ParaView's SDK).
add_executable(consolidate consolidate.cxx CommandLine.cxx Render.cxx)
target_link_libraries(consolidate PRIVATE
  PointCloudConsolidation
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry VTK::IOPLY VTK::IOXML
  VTK::ImagingCore VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType)
vtk_module_autoinit(TARGETS consolidate MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
# The module's library is installed next to the plugin, not in lib/: the installed tool looks there.
file(RELATIVE_PATH pcc_bin_to_module "/${CMAKE_INSTALL_BINDIR}" "/${pcc_module_library_dir}")
set_target_properties(consolidate PROPERTIES INSTALL_RPATH "$ORIGIN/${pcc_bin_to_module}")
install(TARGETS consolidate)
