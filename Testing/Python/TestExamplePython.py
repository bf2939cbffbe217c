"""The pvpython example Examples/Python/consolidate_file.py on a small scan written as XYZ.

Run by ctest as: pvpython TestExamplePython.py <example> <Xvfb> <plugin.so> <output dir>
(the wrapped package on PYTHONPATH, to write the scan and read the result back).
"""
import os
import subprocess
import sys

from pointcloudconsolidation import (vtkPointCloudReader, vtkPointCloudWriter,
                                     vtkSampleShapeSource, vtkVirtualScanner)
from virtual_display import virtual_display
from vtkmodules.vtkIOImage import vtkPNGReader

example, xvfb, plugin, output = sys.argv[1:5]
os.makedirs(output, exist_ok=True)
scan_file, result_file, picture = (os.path.join(output, name)
                                   for name in ("scan.xyz", "consolidated.ply", "consolidated.png"))
for path in (result_file, picture):
    if os.path.exists(path):
        os.remove(path)

shape = vtkSampleShapeSource()
scanner = vtkVirtualScanner()
scanner.SetInputConnection(shape.GetOutputPort())
scanner.SetTargetNumberOfPoints(8000)
scanner.SetDepthNoise(0.002)
writer = vtkPointCloudWriter()
writer.SetInputConnection(scanner.GetOutputPort())
writer.SetFileName(scan_file)
assert writer.Write() == 1

pvpython = sys.executable if "pvpython" in os.path.basename(sys.executable) else "pvpython"
with virtual_display(xvfb) as display:
    run = subprocess.run([pvpython, example, scan_file, result_file, picture, "--plugin", plugin],
                         env=dict(os.environ, DISPLAY=display), timeout=300, capture_output=True,
                         text=True)
print(run.stdout, run.stderr[-2000:])
assert run.returncode == 0, run.returncode
assert " out; " in run.stdout and "passes" in run.stdout, run.stdout

reader = vtkPointCloudReader()
reader.SetFileName(result_file)
reader.Update()
points = reader.GetOutput()
assert points.GetNumberOfPoints() > 4000, points.GetNumberOfPoints()
assert points.GetPointData().GetNormals() is not None, "the PLY keeps the normals"
png = vtkPNGReader()
png.SetFileName(picture)
png.Update()
assert png.GetOutput().GetDimensions()[:2] == (800, 600)
print("example OK: %d points with normals in %s" % (points.GetNumberOfPoints(), result_file))
