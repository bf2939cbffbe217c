# Bench-only peers: CGAL's WLOP, its jet normals + MST orientation and its whole chain (outliers,
# WLOP, normals, orientation, edge-aware up-sampling), built by scripts/bench when
# libcgal-dev is installed. A project of its own so that CGAL never becomes a dependency of the
# module, the tests or CI.
cmake_minimum_required(VERSION 3.16)
project(PCCBenchCGALPeer CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif ()
find_package(CGAL REQUIRED)
# Parallel_tag falls back to sequential code without TBB: require it, so 2 threads really are 2.
find_package(TBB REQUIRED)
include(CGAL_TBB_support)
# jet_estimate_normals fits its jets with Eigen's SVD.
find_package(Eigen3 3.1.0 REQUIRED)
include(CGAL_Eigen3_support)
add_executable(cgal_wlop cgal_wlop.cxx)
target_link_libraries(cgal_wlop PRIVATE CGAL::CGAL CGAL::TBB_support)
add_executable(cgal_normals cgal_normals.cxx)
target_link_libraries(cgal_normals PRIVATE CGAL::CGAL CGAL::TBB_support CGAL::Eigen3_support)
add_executable(cgal_pipeline cgal_pipeline.cxx)
target_link_libraries(cgal_pipeline PRIVATE CGAL::CGAL CGAL::TBB_support CGAL::Eigen3_support)
