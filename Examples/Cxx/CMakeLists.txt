# A minimal C++ program using the module as a VTK pipeline.
add_executable(ScanAndEvaluate ScanAndEvaluate.cxx)
target_link_libraries(ScanAndEvaluate PRIVATE PointCloudConsolidation)

# Consolidate/ is a project of its own, built against the installed module (its CMakeLists.txt);
# built here too, so a change of the module's API breaks the build at once.
add_executable(ConsolidateFile Consolidate/ConsolidateFile.cxx)
target_link_libraries(ConsolidateFile PRIVATE PointCloudConsolidation)

# The real use: install into a temporary prefix, configure and build Consolidate/ against it with
# find_package(PointCloudConsolidation), run it on a small scan.
if (BUILD_TESTING)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME TestExampleCxxInstalled
    COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/TestConsolidateFileInstalled.py"
            "${CMAKE_COMMAND}" "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/Consolidate"
            $<TARGET_FILE:consolidate> "${CMAKE_CURRENT_BINARY_DIR}/installed-example"
            "${pcc_sanitizer_flags}")
  set_tests_properties(TestExampleCxxInstalled PROPERTIES TIMEOUT 900)
endif ()
