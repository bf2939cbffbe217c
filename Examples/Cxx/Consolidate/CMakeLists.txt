# A program built against the INSTALLED module: a project of its own.
#
#   cmake -S Examples/Cxx/Consolidate -B build-example \
#     -DCMAKE_PREFIX_PATH=<the prefix PointCloudConsolidation was installed to>
#   cmake --build build-example
#   build-example/ConsolidateFile scan.xyz consolidated.ply
cmake_minimum_required(VERSION 3.16)
# C too: ParaView's package configuration probes HDF5 with the C compiler.
project(ConsolidateFile LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# Brings the module's target and the VTK (ParaView's, for a plugin build) it was built against.
find_package(PointCloudConsolidation REQUIRED)
message(STATUS "PointCloudConsolidation: library and plugin in ${PointCloudConsolidation_LIBRARY_DIR}")

add_executable(ConsolidateFile ConsolidateFile.cxx)
target_link_libraries(ConsolidateFile PRIVATE PointCloudConsolidation)
