cmake_minimum_required(VERSION 3.16)
project(PointCloudConsolidation VERSION 0.1.0 LANGUAGES C CXX)

# Release unless the user asks otherwise.
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PCC_USE_PARAVIEW "Build the ParaView plugin (needs ParaView's SDK); OFF builds the module against plain VTK" ON)
option(PCC_ENABLE_SANITIZERS "Build with -fsanitize=address,undefined" OFF)
option(BUILD_TESTING "Build the tests" ON)
option(BUILD_SHARED_LIBS "Shared libraries (ParaView loads the plugin as one)" ON)

add_compile_options(-Wall -Wextra)
# Nothing here reads errno after a math call; with it set, every std::sqrt carries a branch to the
# library call, and a loop holding one is not vectorized (the WLOP kernels' weights).
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-fno-math-errno)
endif ()
set(pcc_sanitizer_flags "")
if (PCC_ENABLE_SANITIZERS)
  # float-cast-overflow is not part of GCC's 'undefined' group; casts of out-of-range values matter here.
  set(pcc_sanitizer_flags "-fsanitize=address,undefined,float-cast-overflow")
  add_compile_options(${pcc_sanitizer_flags} -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(${pcc_sanitizer_flags})
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# The VTK modules our module depends on (see Filters/vtk.module); find_package needs the same list.
set(pcc_vtk_components
  CommonCore CommonDataModel CommonExecutionModel FiltersCore FiltersPoints FiltersSources IOCore
  IOXML IOXMLParser)
# ... and those the command-line tool adds (PNG rendering).
set(pcc_cli_components ImagingCore IOGeometry IOImage RenderingCore RenderingFreeType RenderingOpenGL2)

# The installed CMake package: find_package(PointCloudConsolidation) in other projects.
set(pcc_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/PointCloudConsolidation")
string(REPLACE ";" " " pcc_vtk_component_words "${pcc_vtk_components}")

if (PCC_USE_PARAVIEW)
  find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager VTKExtensionsCore)
  # ParaView's config imports VTK but not the rendering modules' own dependencies (X11, GLEW, ...).
  find_package(VTK REQUIRED COMPONENTS ${pcc_cli_components})
  # The plugin build also builds our VTK module (Plugin/CMakeLists.txt names its vtk.module).
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS pcc_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${pcc_plugins}
    AUTOLOAD ${pcc_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    TARGET PointCloudConsolidation_plugins
    # Installs the module target and headers (PointCloudConsolidationPlugin-targets.cmake).
    INSTALL_EXPORT PointCloudConsolidation
    CMAKE_DESTINATION "${pcc_cmake_destination}")
  # paraview_plugin_build puts the module's library next to the plugin.
  set(pcc_module_library_dir
    "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/PointCloudConsolidationPlugin")
  set(pcc_export PointCloudConsolidationPlugin)
  # Its VTK alone: the whole of ParaView would need every package it was built with (HDF5, ...).
  set(pcc_config_dependency
    "find_dependency(VTK COMPONENTS ${pcc_vtk_component_words} PATHS \"${VTK_DIR}\" NO_DEFAULT_PATH)")
else ()
  find_package(VTK REQUIRED COMPONENTS ${pcc_vtk_components} ${pcc_cli_components})
  vtk_module_scan(
    MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
    REQUEST_MODULES PointCloudConsolidation
    PROVIDES_MODULES pcc_modules)
  vtk_module_build(MODULES ${pcc_modules} INSTALL_HEADERS ON
    PACKAGE PointCloudConsolidation
    INSTALL_EXPORT PointCloudConsolidation
    CMAKE_DESTINATION "${pcc_cmake_destination}")
  set(pcc_module_library_dir "${CMAKE_INSTALL_LIBDIR}")
  set(pcc_export PointCloudConsolidation)
  # The VTK it was built against first (it may not be on the default search path, e.g. the one
  # inside ParaView's SDK).
  set(pcc_config_dependency
    "find_dependency(VTK COMPONENTS ${pcc_vtk_component_words} HINTS \"${VTK_DIR}\")")
endif ()

# Python wrapping: `from pointcloudconsolidation import vtkIterativeConsolidation` in pvpython and
# pvbatch (or vtkpython) on plain VTK objects. The wrapped module imports VTK's own (vtkmodules).
option(PCC_WRAP_PYTHON "Wrap the module for Python (needs a VTK built with Python)" ON)
if (PCC_WRAP_PYTHON AND NOT VTK_WRAP_PYTHON)
  message(FATAL_ERROR "PCC_WRAP_PYTHON needs a VTK with Python wrapping; set it OFF to skip")
endif ()
if (PCC_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  # Next to VTK's vtkmodules (lib/python3/dist-packages for Debian's ParaView and VTK).
  set(PCC_PYTHON_DESTINATION "${VTK_PYTHONPATH}" CACHE STRING
    "Where the Python package pointcloudconsolidation goes, relative to the prefix")
  vtk_module_wrap_python(
    MODULES PointCloudConsolidation
    TARGET PointCloudConsolidationPythonModules
    PYTHON_PACKAGE pointcloudconsolidation
    MODULE_DESTINATION "${PCC_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${pcc_module_library_dir}"
    BUILD_STATIC OFF
    INSTALL_HEADERS OFF)
  # The package re-exports the classes: `from pointcloudconsolidation import vtkX`.
  set(pcc_python_init "${CMAKE_BINARY_DIR}/${PCC_PYTHON_DESTINATION}/pointcloudconsolidation/__init__.py")
  file(WRITE "${pcc_python_init}"
    "\"\"\"PointCloudConsolidation: the VTK classes of the module (Liu, Chan and Wang 2012).\"\"\"\n"
    "from .PointCloudConsolidation import *  # noqa: F401,F403\n")
  install(FILES "${pcc_python_init}"
    DESTINATION "${PCC_PYTHON_DESTINATION}/pointcloudconsolidation" COMPONENT python)
endif ()

file(RELATIVE_PATH pcc_config_to_library "/${pcc_cmake_destination}" "/${pcc_module_library_dir}")
configure_file(cmake/PointCloudConsolidationConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${pcc_cmake_destination}/PointCloudConsolidationConfig.cmake" @ONLY)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${pcc_cmake_destination}/PointCloudConsolidationConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${pcc_cmake_destination}/PointCloudConsolidationConfig.cmake"
  "${CMAKE_BINARY_DIR}/${pcc_cmake_destination}/PointCloudConsolidationConfigVersion.cmake"
  DESTINATION "${pcc_cmake_destination}" COMPONENT development)

# Before Examples/: it has a test too.
if (BUILD_TESTING)
  enable_testing()
endif ()
add_subdirectory(Examples)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
