# The VTK module PointCloudConsolidation: filter classes (vtk*.h/.cxx) plus the VTK-free kernels.
set(classes
  vtkAPSSRepulsion
  vtkConsolidationSelection
  vtkInterpolatoryUpsampling
  vtkIterativeConsolidation
  vtkMeanShiftOutlierRemoval
  vtkOrientedNormalEstimation
  vtkPointCloudQuality
  vtkPointCloudReader
  vtkPointCloudUtilities
  vtkPointCloudWriter
  vtkSampleShapeSource
  vtkVirtualScanner
  vtkWLOPFilter)

# Kernels: plain C++17 + Eigen, no VTK (CI greps for it). Headers are private to the module but
# the tests include them directly.
set(kernel_sources
  Kernels/DepthRaster.cxx
  Kernels/Exp.cxx
  Kernels/NormalOrientation.cxx)
set(kernel_headers
  Kernels/AlgebraicQuadric.h
  Kernels/APSS.h
  Kernels/BucketedPoints.h
  Kernels/DepthRaster.h
  Kernels/Exp.h
  Kernels/MeanShift.h
  Kernels/NormalOrientation.h
  Kernels/OneRing.h
  Kernels/PCANormal.h
  Kernels/PNTriangle.h
  Kernels/PointTriangleDistance.h
  Kernels/Random.h
  Kernels/Repulsion.h
  Kernels/Statistics.h
  Kernels/TargetClones.h
  Kernels/WLOP.h)

vtk_module_add_module(PointCloudConsolidation
  CLASSES ${classes}
  SOURCES ${kernel_sources}
  PRIVATE_HEADERS ${kernel_headers})
vtk_module_link(PointCloudConsolidation PRIVATE Eigen3::Eigen)
