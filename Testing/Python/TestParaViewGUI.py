"""The real paraview GUI under a private Xvfb, with the plugin loaded through PV_PLUGIN_PATH:

1. the menus: ApplyFromMenus.xml (QtTesting events) picks Sample Shape, Virtual Scanner and
   Iterative Consolidation from the Sources and Filters menus and presses Apply for each;
   paraview exits non-zero when an entry or widget is missing;
2. the picture: ParaViewGUIScript.py (paraview --script) applies Iterative Consolidation in the
   GUI's render view and saves a screenshot, which must have point pixels: between 2 % and 60 %
   of it lit on the black background (a blank image, or one filled by an error dialog, fails).

Run by ctest as: pvpython TestParaViewGUI.py <paraview> <Xvfb> <plugin dir> <output dir>
"""
import os
import subprocess
import sys

from virtual_display import virtual_display
from vtkmodules.vtkIOImage import vtkPNGReader

paraview, xvfb, plugin_dir, output = sys.argv[1:5]
os.makedirs(output, exist_ok=True)
for name in ("status.txt", "consolidated.png"):
    if os.path.exists(os.path.join(output, name)):
        os.remove(os.path.join(output, name))
here = os.path.dirname(os.path.abspath(__file__))
env = dict(os.environ, PV_PLUGIN_PATH=plugin_dir, PCC_GUI_OUTPUT=output)


def gui(*arguments):
    # --dr: no user settings, so a developer's own ParaView configuration cannot change the result.
    with virtual_display(xvfb) as display:
        run = subprocess.run([paraview, "--dr"] + list(arguments), env=dict(env, DISPLAY=display),
                             timeout=300, capture_output=True, text=True)
    print(run.stdout[-2000:], run.stderr[-2000:])
    return run.returncode


menus = gui("--test-script=" + os.path.join(here, "ApplyFromMenus.xml"), "--exit")
assert menus == 0, "the menu events failed (paraview exit status %d)" % menus
gui("--script=" + os.path.join(here, "ParaViewGUIScript.py"))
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
