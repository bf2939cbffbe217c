# One GoogleTest executable per tested class or kernel (TestClassName.cxx), all sharing a main that
# switches vtkSMPTools to a threaded backend so the tests exercise the threaded code paths.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(pcc_test_main STATIC TestMain.cxx)
target_link_libraries(pcc_test_main PUBLIC PointCloudConsolidation GTest::gtest Eigen3::Eigen)

set(pcc_tests
  TestAPSS
  TestAPSSRepulsion
  TestConsolidationOutliers
  TestConsolidationSelection
  TestDepthRaster
  TestExp
  TestInterpolatoryUpsampling
  TestIterativeConsolidation
  TestMeanShiftOutlierRemoval
  TestOrientedNormalEstimation
  TestPCANormal
  TestPNTriangle
  TestPointCloudIO
  TestPointCloudQuality
  TestPointCloudUtilities
  TestPointTriangleDistance
  TestSampleShapeSource
  TestStatistics
  TestSurround
  TestVirtualScanner
  TestWLOPFilter)
foreach (test IN LISTS pcc_tests)
  # Generous, but a quadratic path on the 200k-duplicate cases would exceed it; the composite
  # runs the whole method on 200k-point scans (about a minute in Release, several under ASan).
  set(timeout 120)
  if (test STREQUAL "TestIterativeConsolidation")
    set(timeout 900)
  endif ()
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE pcc_test_main)
  target_compile_definitions(${test} PRIVATE "PCC_TEST_OUTPUT_DIR=\"${CMAKE_CURRENT_BINARY_DIR}/output\"")
  gtest_discover_tests(${test} DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "PCC_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    TIMEOUT ${timeout})
endforeach ()
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/output")
# TestPointCloudIO compares with VTK's own XML readers and writers.
target_link_libraries(TestPointCloudIO PRIVATE VTK::IOXML)

# The VTK XML tests again, with expat's reparse deferral turned off by a preloaded shim: so the
# reader is checked against the expat of every Debian 12 (see ExpatWithoutReparseDeferral.c). Not
# under the sanitizers, whose runtime must be the first library loaded.
if (NOT PCC_ENABLE_SANITIZERS)
  add_library(pcc_expat_without_deferral MODULE ExpatWithoutReparseDeferral.c)
  target_link_libraries(pcc_expat_without_deferral PRIVATE ${CMAKE_DL_LIBS})
  add_test(NAME PointCloudIO.WithoutReparseDeferral
    COMMAND TestPointCloudIO "--gtest_filter=PointCloudIO.*Vtp*:PointCloudIO.*Vtu*:PointCloudIO.VtksOwn*")
  set_tests_properties(PointCloudIO.WithoutReparseDeferral PROPERTIES TIMEOUT 120
    ENVIRONMENT "LD_PRELOAD=$<TARGET_FILE:pcc_expat_without_deferral>;PCC_EXPAT_WITHOUT_DEFERRAL=1;PCC_TEST_OUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/output-without-deferral")
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/output-without-deferral")
endif ()
