"""The demo as a ParaView Python script, in the style of Tools > Start Trace.

A virtual scan of the built-in two-legged shape (front and back views, 2 % outliers), Iterative
Consolidation on it, and two views side by side: the raw scan with its outliers in red, and the
consolidated points as Point Gaussian spheres with the particles' normals as arrows.

In the GUI: load the plugin (Tools > Manage Plugins > Load New, or PV_PLUGIN_PATH), then
View > Python Shell > Run Script and pick this file; or start `paraview --script=demo.py`.
In pvpython or pvbatch: `pvbatch demo.py [--plugin PATH] [--screenshot demo.png]` (pictures need a
display: `xvfb-run -a -s -noreset pvbatch ...` without one). Set VTK_SMP_BACKEND_IN_USE=STDThread before
starting ParaView to use every core (about 20 s on two cores).
"""
import sys

from paraview.simple import *  # noqa: F403 (the ParaView idiom)

# Command-line options only when run by pvpython/pvbatch (the GUI's Run Script passes none).
arguments = sys.argv[1:] if sys.argv and sys.argv[0].endswith(".py") else []
if "--plugin" in arguments:
    LoadPlugin(arguments[arguments.index("--plugin") + 1], remote=False, ns=globals())
if "IterativeConsolidation" not in globals():
    raise RuntimeError("load the PointCloudConsolidation plugin first (Tools > Manage Plugins)")

# --- the pipeline ------------------------------------------------------------------------------
sampleShape1 = SampleShape(registrationName="SampleShape1")
sampleShape1.Shape = "Two legs"

virtualScanner1 = VirtualScanner(registrationName="VirtualScanner1", Input=sampleShape1)
virtualScanner1.NumberOfViews = 2
virtualScanner1.TargetNumberOfPoints = 60000
virtualScanner1.DepthNoise = 0.002
virtualScanner1.OutlierFraction = 0.02

iterativeConsolidation1 = IterativeConsolidation(registrationName="IterativeConsolidation1",
                                                 Input=virtualScanner1)
# Every setting at its default; the lengths it chose are in the Information panel's properties
# (ComputedSupportRadius, NumberOfIterationsRun, ...).

# Arrows along the normals of the final particles (output port "Particles").
glyph1 = Glyph(registrationName="Glyph1", Input=OutputPort(iterativeConsolidation1, 1),
               GlyphType="Arrow")
glyph1.OrientationArray = ["POINTS", "Normals"]
glyph1.ScaleArray = ["POINTS", "No scale array"]
glyph1.ScaleFactor = 0.08
glyph1.GlyphMode = "Every Nth Point"
glyph1.Stride = 10

# --- the views ---------------------------------------------------------------------------------
layout1 = CreateLayout("Consolidation demo")
scanView = CreateView("RenderView")
AssignViewToLayout(view=scanView, layout=layout1, hint=0)
layout1.SplitHorizontal(0, 0.5)
resultView = CreateView("RenderView")
AssignViewToLayout(view=resultView, layout=layout1, hint=2)

scanDisplay = Show(virtualScanner1, scanView)
scanDisplay.SetRepresentationType("Points")
scanDisplay.PointSize = 2
ColorBy(scanDisplay, ("POINTS", "IsOutlier"))
isOutlierLUT = GetColorTransferFunction("IsOutlier")
isOutlierLUT.InterpretValuesAsCategories = 1
isOutlierLUT.Annotations = ["0", "surface", "1", "outlier", "2", "near outlier"]
isOutlierLUT.IndexedColors = [0.6, 0.6, 0.65, 0.85, 0.1, 0.1, 0.95, 0.55, 0.1]

resultDisplay = Show(iterativeConsolidation1, resultView)
resultDisplay.SetRepresentationType("Point Gaussian")
resultDisplay.ShaderPreset = "Sphere"
resultDisplay.GaussianRadius = 0.008
resultDisplay.ColorArrayName = ["POINTS", ""]
resultDisplay.AmbientColor = resultDisplay.DiffuseColor = [0.45, 0.6, 0.95]
glyphDisplay = Show(glyph1, resultView)
glyphDisplay.ColorArrayName = ["POINTS", ""]
glyphDisplay.AmbientColor = glyphDisplay.DiffuseColor = [0.95, 0.75, 0.2]

# The same camera in both views: from the front-right, z up.
for view in (scanView, resultView):
    view.OrientationAxesVisibility = 0
    view.CameraPosition = [1.5, -3.5, 1.5]
    view.CameraFocalPoint = [0.0, 0.0, 0.9]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    ResetCamera(view)
AddCameraLink(scanView, resultView, "CameraLink1")
SetActiveSource(iterativeConsolidation1)
SetActiveView(resultView)
Render(scanView)
Render(resultView)

if "--screenshot" in arguments:
    SaveScreenshot(arguments[arguments.index("--screenshot") + 1], layout1,
                   ImageResolution=[1000, 500])
