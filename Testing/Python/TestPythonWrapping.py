"""pvpython test: the module's classes used directly, as plain VTK objects, without the plugin.

A small pipeline of wrapped classes (shape -> scan -> consolidation -> quality -> writer ->
reader), the computed values read back, the static utilities, and an error caught through an
ErrorEvent observer.

Run by ctest as: pvpython TestPythonWrapping.py <scratch dir> (the package on PYTHONPATH).
"""
import os
import sys

from pointcloudconsolidation import (vtkIterativeConsolidation, vtkPointCloudQuality,
                                     vtkPointCloudReader, vtkPointCloudUtilities,
                                     vtkPointCloudWriter, vtkSampleShapeSource, vtkVirtualScanner)
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonDataModel import vtkPolyData

scratch = sys.argv[1]
os.makedirs(scratch, exist_ok=True)

shape = vtkSampleShapeSource()
shape.SetShapeToTorus()
scanner = vtkVirtualScanner()
scanner.SetInputConnection(shape.GetOutputPort())
scanner.SetTargetNumberOfPoints(8000)
scanner.SetDepthNoise(0.002)
scanner.SetRandomSeed(7)

consolidation = vtkIterativeConsolidation()
consolidation.SetInputConnection(scanner.GetOutputPort())
consolidation.SetMaximumNumberOfIterations(3)
consolidation.SetOutputModeToAugmented()
consolidation.Update()
out = consolidation.GetOutput()
raw = scanner.GetOutput()
assert isinstance(out, vtkPolyData)
# Augmented: the inliers unmoved plus the merged points.
assert out.GetNumberOfPoints() >= raw.GetNumberOfPoints() - consolidation.GetNumberOfOutlierPoints()
assert 0 < consolidation.GetNumberOfIterationsRun() <= 3
assert consolidation.GetComputedSupportRadius() > 0
inserted = out.GetPointData().GetArray("Inserted")
assert sum(inserted.GetValue(i) for i in range(inserted.GetNumberOfTuples())) == \
    consolidation.GetNumberOfMergedPoints()

quality = vtkPointCloudQuality()
quality.SetInputConnection(consolidation.GetOutputPort())
quality.SetReferenceConnection(shape.GetOutputPort())
quality.SetNumberOfSurfaceSamples(20000)
quality.Update()
median = quality.GetOutput().GetFieldData().GetArray("AccuracyMedian").GetValue(0)
assert 0 < median < 0.002, median  # the inliers keep their noise of 0.2 % of the diagonal

# Write and read back: the arrays survive.
path = os.path.join(scratch, "torus.ply")
writer = vtkPointCloudWriter()
writer.SetInputConnection(consolidation.GetOutputPort())
writer.SetFileName(path)
assert writer.Write() == 1
reader = vtkPointCloudReader()
reader.SetFileName(path)
reader.Update()
assert reader.GetOutput().GetNumberOfPoints() == out.GetNumberOfPoints()
assert reader.GetOutput().GetPointData().GetArray("Inserted") is not None

# Static utilities.
diagonal = vtkPointCloudUtilities.GetBoundingBoxDiagonal(shape.GetOutput())
# The torus of radii 1 and 0.35: a box of 2.7 x 2.7 x 0.7, diagonal 3.882.
assert abs(diagonal - 3.882) < 0.005, diagonal

# An error arrives as an ErrorEvent with its message (and nothing is printed).
messages = []


@calldata_type(VTK_STRING)
def record(caller, event, text):
    messages.append(text)


tiny = vtkPolyData()
bad = vtkIterativeConsolidation()
bad.AddObserver("ErrorEvent", record)
bad.SetInputData(tiny)
bad.Update()
assert any("at least 50 input points" in text for text in messages), messages
assert bad.GetOutput().GetNumberOfPoints() == 0
print("wrapped classes OK: %d -> %d points, %d merged, median %.5f; error: %s"
      % (raw.GetNumberOfPoints(), out.GetNumberOfPoints(), consolidation.GetNumberOfMergedPoints(),
         median, messages[0].strip().splitlines()[-1]))
