"""The real paraview GUI under xvfb-run: the plugin loads through PV_PLUGIN_PATH, Iterative
Consolidation runs in the GUI and its screenshot shows the points.

Run by ctest as: pvpython TestParaViewGUI.py <paraview> <xvfb-run> <plugin dir> <output dir>
The screenshot must have point pixels: between 2 % and 60 % of it lit on the black background
(a blank image, or one filled by an error dialog, fails).
"""
import os
import subprocess
import sys

from vtkmodules.vtkIOImage import vtkPNGReader

paraview, xvfb_run, plugin_dir, output = sys.argv[1:5]
os.makedirs(output, exist_ok=True)
for name in ("status.txt", "consolidated.png"):
    if os.path.exists(os.path.join(output, name)):
        os.remove(os.path.join(output, name))
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ParaViewGUIScript.py")
env = dict(os.environ, PV_PLUGIN_PATH=plugin_dir, PCC_GUI_OUTPUT=output)
# --dr: no user settings, so a developer's own ParaView configuration cannot change the result.
run = subprocess.run([xvfb_run, "-a", "-s", "-screen 0 1280x1024x24", paraview, "--dr",
                      "--script=" + script], env=env, timeout=300, capture_output=True, text=True)
print(run.stdout[-2000:], run.stderr[-2000:])
with open(os.path.join(output, "status.txt")) as f:
    status = f.read()
assert status.startswith("ok"), status
reader = vtkPNGReader()
reader.SetFileName(os.path.join(output, "consolidated.png"))
reader.Update()
image = reader.GetOutput()
width, height, _ = image.GetDimensions()
pixels = image.GetPointData().GetScalars()
lit = sum(1 for i in range(pixels.GetNumberOfTuples()) if max(pixels.GetTuple(i)[:3]) > 64)
fraction = lit / float(width * height)
print("GUI: %s, screenshot %dx%d, %.1f %% lit" % (status.strip(), width, height, 100 * fraction))
assert (width, height) == (640, 480), (width, height)
assert 0.02 < fraction < 0.6, fraction
