"""Consolidate a point-cloud file with ParaView's Python: save the result as PLY and a picture.

    pvpython consolidate_file.py scan.xyz consolidated.ply [picture.png] [--plugin PATH]

The input is any file the plugin's reader takes (.xyz .txt .pts .csv .pcd .ply .vtp .vtu .off .obj).
The plugin is found by PV_PLUGIN_PATH (autoload) or by --plugin, the path of
PointCloudConsolidationPlugin.so. The picture needs a display: without one, run it under
`xvfb-run -a -s -noreset pvpython ...` (Debian's ParaView renders through X). The core is five lines:

    from paraview.simple import *
    LoadPlugin("PointCloudConsolidationPlugin.so", remote=False, ns=globals())
    scan = PointCloudReader(FileName="scan.xyz")
    result = IterativeConsolidation(Input=scan)
    SaveData("consolidated.ply", proxy=result)
"""
import argparse

from paraview.simple import *  # noqa: F403 (the ParaView idiom)

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("input", help="the raw scan")
parser.add_argument("output", help="the consolidated points (.ply, with normals)")
parser.add_argument("picture", nargs="?", help="a PNG of the result")
parser.add_argument("--plugin", help="path of PointCloudConsolidationPlugin.so")
parser.add_argument("--augmented", action="store_true",
                    help="keep the input's points unmoved and add the filled-in ones")
args = parser.parse_args()

if args.plugin:
    LoadPlugin(args.plugin, remote=False, ns=globals())
if "IterativeConsolidation" not in globals():
    parser.error("the plugin is not loaded: set PV_PLUGIN_PATH or pass --plugin")

scan = PointCloudReader(FileName=args.input)
result = IterativeConsolidation(Input=scan)
if args.augmented:
    result.OutputMode = "Augmented"
result.UpdatePipeline()
# What the automatic settings came to (read-only properties, refreshed after an update).
result.UpdatePropertyInformation()
computed = {name: result.GetProperty(name).GetData() for name in (
    "NumberOfIterationsRun", "ComputedSupportRadius", "NumberOfOutlierPoints",
    "NumberOfMergedPoints")}
print("%d points in, %d out; %d passes, h = %g, %d outliers removed, %d points merged" % (
    scan.GetDataInformation().GetNumberOfPoints(), result.GetDataInformation().GetNumberOfPoints(),
    computed["NumberOfIterationsRun"], computed["ComputedSupportRadius"],
    computed["NumberOfOutlierPoints"], computed["NumberOfMergedPoints"]))
# ParaView's PLY writer keeps the points and the active normals.
SaveData(args.output, proxy=result)

if args.picture:
    view = CreateRenderView()
    view.OrientationAxesVisibility = 0
    display = Show(result, view)
    display.PointSize = 2
    if args.augmented:
        # The points filled into the holes in another colour than the measured ones.
        ColorBy(display, ("POINTS", "Inserted"))
        display.RescaleTransferFunctionToDataRange(True)
    # From the front (-y), z up: the scanner's default ring of views turns about z.
    view.CameraPosition = [0.0, -1.0, 0.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    ResetCamera(view)
    SaveScreenshot(args.picture, view, ImageResolution=[800, 600])
