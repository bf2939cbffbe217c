add_subdirectory(Cxx)

# The command-line tool end to end (any Python 3: the test uses the standard library only).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME TestConsolidateCLI
  COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestConsolidateCLI.py"
          $<TARGET_FILE:consolidate> "${CMAKE_CURRENT_BINARY_DIR}/cli-output")

# Where the wrapped package pointcloudconsolidation is in the build tree.
set(pcc_pythonpath "${CMAKE_BINARY_DIR}/${PCC_PYTHON_DESTINATION}")

# The ParaView plugin through pvpython (only when the plugin is built).
if (PCC_USE_PARAVIEW)
  find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
  add_test(NAME TestPluginProxies
    COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginProxies.py"
            $<TARGET_FILE:PointCloudConsolidationPlugin> "${PROJECT_SOURCE_DIR}/Plugin"
            "${CMAKE_CURRENT_BINARY_DIR}/plugin-proxies")
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/plugin-proxies")
  # ParaView only logs a bad XML element (e.g. an unknown domain) and carries on: fail on any error line.
  set_tests_properties(TestPluginProxies PROPERTIES
    ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread;PYTHONPATH=${pcc_pythonpath}"
    FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:")
endif ()

# The Python wrapping: the XML against the classes, and the classes used directly in pvpython.
if (PCC_USE_PARAVIEW AND PCC_WRAP_PYTHON)
  add_test(NAME TestPluginXML
    COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginXML.py"
            "${PROJECT_SOURCE_DIR}/Plugin")
  set_tests_properties(TestPluginXML PROPERTIES
    ENVIRONMENT "PYTHONPATH=${pcc_pythonpath}"
    FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:")
  add_test(NAME TestPythonWrapping
    COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPythonWrapping.py"
            "${CMAKE_CURRENT_BINARY_DIR}/python-wrapping")
  set_tests_properties(TestPythonWrapping PROPERTIES
    ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread;PYTHONPATH=${pcc_pythonpath}"
    FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:")
endif ()

# The real paraview GUI under a virtual X server: the plugin autoloads from PV_PLUGIN_PATH, Iterative
# Consolidation runs and the screenshot must show points (needs xvfb and libgl1-mesa-dri; each test starts its own Xvfb).
if (PCC_USE_PARAVIEW)
  find_program(PARAVIEW_EXECUTABLE paraview)
  find_program(XVFB_EXECUTABLE Xvfb)
  if (PARAVIEW_EXECUTABLE AND XVFB_EXECUTABLE)
    add_test(NAME TestParaViewGUI
      COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestParaViewGUI.py"
              "${PARAVIEW_EXECUTABLE}" "${XVFB_EXECUTABLE}"
              $<TARGET_FILE_DIR:PointCloudConsolidationPlugin> "${CMAKE_CURRENT_BINARY_DIR}/gui")
    set_tests_properties(TestParaViewGUI PROPERTIES
      ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread"
      FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:"
      TIMEOUT 400)
    # The pvpython example (its picture needs a display too).
    if (PCC_WRAP_PYTHON)
      add_test(NAME TestExamplePython
        COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestExamplePython.py"
                "${PROJECT_SOURCE_DIR}/Examples/Python/consolidate_file.py" "${XVFB_EXECUTABLE}"
                $<TARGET_FILE:PointCloudConsolidationPlugin> "${CMAKE_CURRENT_BINARY_DIR}/example-python")
      set_tests_properties(TestExamplePython PROPERTIES
        ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread;PYTHONPATH=${pcc_pythonpath}"
        FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:"
        TIMEOUT 400)
    endif ()
  else ()
    message(STATUS "TestParaViewGUI and TestExamplePython skipped: paraview or Xvfb not found")
  endif ()
endif ()
