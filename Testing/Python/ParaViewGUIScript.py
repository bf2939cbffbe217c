"""Runs inside the paraview GUI (paraview --script=...), started by TestParaViewGUI.py.

The plugin must already be loaded (PV_PLUGIN_PATH autoload: this script calls no LoadPlugin). It
applies Iterative Consolidation to a virtual scan in the GUI's own pipeline and render view, saves
a screenshot and a status file, and quits the application (the GUI has no quit call for scripts).
"""
import os
import traceback

output = os.environ["PCC_GUI_OUTPUT"]
status = "failed"
try:
    from paraview.simple import *  # noqa: F403 (the ParaView idiom)
    from paraview import servermanager

    shape = SampleShape(Shape="Sphere")
    scan = VirtualScanner(Input=shape, TargetNumberOfPoints=20000, DepthNoise=0.002,
                          OutlierFraction=0.01, RandomSeed=3)
    consolidated = IterativeConsolidation(Input=scan)
    SetActiveSource(consolidated)  # the properties panel builds its widgets for it
    view = GetActiveViewOrCreate("RenderView")
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    view.OrientationAxesVisibility = 0
    display = Show(consolidated, view)
    display.AmbientColor = display.DiffuseColor = [1.0, 1.0, 1.0]
    display.PointSize = 2
    view.CameraPosition = [0.0, -4.0, 2.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    ResetCamera(view)
    Render(view)
    SaveScreenshot(os.path.join(output, "consolidated.png"), view, ImageResolution=[640, 480])
    points = consolidated.GetDataInformation().GetNumberOfPoints()
    status = "ok %d points" % points
except Exception:  # the status file carries the traceback to the driver
    status = "failed\n" + traceback.format_exc()
finally:
    with open(os.path.join(output, "status.txt"), "w") as f:
        f.write(status + "\n")
    os._exit(0)
