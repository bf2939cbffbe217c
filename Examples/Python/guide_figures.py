"""Render every picture of docs/user-guide.md with the plugin's proxies (rerun after changes).

    xvfb-run -a -s -noreset pvbatch Examples/Python/guide_figures.py [--plugin PATH] [--out docs/images]
                                                        [--only NAME ...]

Each figure is a grid of small panels, one render view each, joined into one PNG
(<out>/guide-<name>.png; names: before-after, passes, outliers, thin-parts, undersides,
frozen). The quality figures of
every panel (Point Cloud Quality against the true surface) are printed and written next to it
(<out>/guide-<name>.txt), so the numbers in the guide can be checked against the pictures.
Deterministic: fixed seeds, the same points on every run. The plugin is PV_PLUGIN_PATH's
(autoload) or --plugin, the path of PointCloudConsolidationPlugin.so. With
VTK_SMP_BACKEND_IN_USE=STDThread every core is used.
"""
import argparse
import os
import tempfile
import time

from paraview.simple import *  # noqa: F403 (the ParaView idiom)
from paraview import servermanager
from vtkmodules.vtkFiltersCore import vtkImageAppend
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkImagingCore import vtkImageConstantPad

FIGURES = ("before-after", "passes", "outliers", "thin-parts", "undersides", "frozen")
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--plugin", help="path of PointCloudConsolidationPlugin.so")
here = os.path.dirname(os.path.abspath(__file__))
parser.add_argument("--out", help="where the PNGs go (default docs/images)",
                    default=os.path.normpath(os.path.join(here, "..", "..", "docs", "images")))
parser.add_argument("--only", nargs="*", choices=FIGURES, help="figures to render (default all)")
args = parser.parse_args()
if args.plugin:
    LoadPlugin(args.plugin, remote=False, ns=globals())
if "IterativeConsolidation" not in globals():
    parser.error("the plugin is not loaded: set PV_PLUGIN_PATH or pass --plugin")
os.makedirs(args.out, exist_ok=True)
scratch = tempfile.mkdtemp(prefix="guide-figures-")
report = []

GREY, RED, BLUE, BLACK = [0.55, 0.57, 0.6], [0.85, 0.12, 0.1], [0.15, 0.35, 0.8], [0.1, 0.1, 0.1]


def say(text):
    print(text, flush=True)
    report.append(text)


def quality(points, shape, scan):
    """Point Cloud Quality's figures as a dict (fractions of the diagonal)."""
    q = PointCloudQuality(Input=points, Reference=shape, RawScan=scan)
    q.UpdatePipeline()
    data = servermanager.Fetch(q).GetFieldData()
    Delete(q)
    return {data.GetArrayName(i): data.GetArray(i).GetValue(0)
            for i in range(data.GetNumberOfArrays())}


def describe(name, points, shape, scan):
    f = quality(points, shape, scan)
    say("%-34s %6d points, accuracy mean %.3f %% median %.3f %%, outlier residue %.2f %%, "
        "completeness(1 %%) %.1f %%, hole fill %s, NN CV %.2f" % (
            name, f["Points"], 100 * f["AccuracyMean"], 100 * f["AccuracyMedian"],
            100 * f["OutlierResidue"], 100 * f["Completeness01"],
            "-" if f["HoleFill"] != f["HoleFill"] else "%.1f %%" % (100 * f["HoleFill"]),
            f["UniformityCV"]))
    return f


def computed(filter_proxy):
    filter_proxy.UpdatePropertyInformation()
    return {name: filter_proxy.GetProperty(name).GetData() for name in (
        "NumberOfIterationsRun", "ComputedSupportRadius", "ComputedAverageSpacing",
        "NumberOfOutlierPoints", "NumberOfMergedPoints")}


def category_colours(array, colours):
    """A categorical colour map: value i is drawn in colours[i]."""
    lut = GetColorTransferFunction(array)
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = sum([[str(i), str(i)] for i in range(len(colours))], [])
    lut.IndexedColors = sum(colours, [])
    return lut


def panel(layers, title, camera, size, zoom, fit):
    """Render [(source, colour or (array, colours)), ...] in a fresh view; returns a PNG path.

    camera = (direction from the focal point to the eye, view up); the view frames the bounds of
    the proxy `fit`, the same for every panel of a figure, so their scales compare."""
    view = CreateRenderView()
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    for source, colour in layers:
        display = Show(source, view)
        display.SetRepresentationType("Points")
        display.PointSize = 2
        # Shaded spheres for points with normals (the consolidated ones): ParaView does not light
        # plain points, so a surface of them would be a flat silhouette. Raw scans stay flat,
        # which also keeps their noisy PNGs small.
        display.RenderPointsAsSpheres = int("Normals" in source.PointData.keys())
        if isinstance(colour, tuple):
            ColorBy(display, ("POINTS", colour[0]))
            display.LookupTable = category_colours(colour[0], colour[1])
            display.SetScalarBarVisibility(view, False)
        else:
            display.ColorArrayName = ["POINTS", ""]
            display.AmbientColor = display.DiffuseColor = colour
    label = Text(Text=title)
    text = Show(label, view)
    text.FontSize = 13
    text.Color = BLACK
    text.WindowLocation = "Upper Center"
    direction, up = camera
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraPosition = direction
    view.CameraViewUp = up
    view.CameraParallelProjection = 1
    fit.UpdatePipeline()
    view.ResetCamera(*fit.GetDataInformation().GetBounds())
    view.GetActiveCamera().Zoom(zoom)
    path = os.path.join(scratch, "panel-%d.png" % len(os.listdir(scratch)))
    SaveScreenshot(path, view, ImageResolution=list(size))
    Delete(view)
    del view
    return path


def save_grid(name, rows):
    """Join rows of panel PNGs (first row on top) into <out>/guide-<name>.png."""
    stack = vtkImageAppend()
    stack.SetAppendAxis(1)
    readers = []
    for row in reversed(rows):  # image y grows upwards
        line = vtkImageAppend()
        line.SetAppendAxis(0)
        for path in row:
            reader = vtkPNGReader()
            reader.SetFileName(path)
            readers.append(reader)
            line.AddInputConnection(reader.GetOutputPort())
        line.Update()
        stack.AddInputConnection(line.GetOutputPort())
        readers.append(line)
    stack.Update()
    image = stack.GetOutput()
    if image.GetNumberOfScalarComponents() == 4:  # drop alpha
        pad = vtkImageConstantPad()
        pad.SetInputData(image)
        pad.SetOutputNumberOfScalarComponents(3)
        pad.Update()
        image = pad.GetOutput()
    path = os.path.join(args.out, "guide-%s.png" % name)
    writer = vtkPNGWriter()
    writer.SetCompressionLevel(9)
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()
    print("wrote %s (%d KB)" % (path, os.path.getsize(path) // 1024))
    say("%s: %d x %d pixels" % (os.path.basename(path), image.GetDimensions()[0],
                                image.GetDimensions()[1]))


def timed(proxy):
    """Update; the time is printed only (the .txt files stay the same from run to run)."""
    start = time.time()
    proxy.UpdatePipeline()
    print("  (%.1f s)" % (time.time() - start), flush=True)


# The demo's shape and scan, smaller: the two-legged body seen from the front and the back, so
# the sides of the legs and the crotch are missed; 2 % box outliers, depth noise 0.2 % of D.
legs = SampleShape(Shape="Two legs")
legs_scan = VirtualScanner(Input=legs, NumberOfViews=2, TargetNumberOfPoints=60000,
                           DepthNoise=0.002, OutlierFraction=0.02, RandomSeed=1)
FRONT = ([0.45, -1.0, 0.3], [0.0, 0.0, 1.0])
SIDE = ([1.0, -0.25, 0.15], [0.0, 0.0, 1.0])
TALL = (200, 330)
ZOOM = 1.45


def before_after():
    say("--- before-after: two-legs scan, 2 views, 60k points, 2 % outliers, noise 0.2 %")
    result = IterativeConsolidation(Input=legs_scan)
    timed(result)
    say("Iterative Consolidation, defaults: %s" % computed(result))
    describe("raw scan", legs_scan, legs, legs_scan)
    describe("consolidated", result, legs, legs_scan)
    save_grid("before-after", [[
        panel([(legs_scan, ("IsOutlier", [GREY, RED, RED]))], "raw scan", FRONT, TALL, ZOOM, legs),
        panel([(result, BLUE)], "consolidated", FRONT, TALL, ZOOM, legs),
        panel([(legs_scan, ("IsOutlier", [GREY, RED, RED]))], "raw, side", SIDE, TALL, ZOOM, legs),
        panel([(result, BLUE)], "consolidated, side", SIDE, TALL, ZOOM, legs)]])
    Delete(result)


def passes():
    say("--- passes (the paper's Fig. 2): without and with the repulsion, pass by pass")
    raw = [(legs_scan, ("IsOutlier", [GREY, RED, RED]))]
    row = [panel(raw, "raw scan", SIDE, TALL, ZOOM, legs)]
    # The last panel is the default run (Maximum Number Of Iterations 10), which stops by itself
    # when a pass merges almost nothing: the same result as "before-after".
    for repulsion, count in ((0, 10), (1, 1), (1, 10)):
        result = IterativeConsolidation(Input=legs_scan, EnableRepulsion=repulsion,
                                        MaximumNumberOfIterations=count)
        timed(result)
        values = computed(result)
        merged = servermanager.Fetch(result).GetFieldData().GetArray("PassMerged")
        per_pass = [int(merged.GetValue(i)) for i in range(merged.GetNumberOfTuples())]
        name = "%s, %d pass%s" % ("repulsion" if repulsion else "no repulsion",
                                  values["NumberOfIterationsRun"],
                                  "" if values["NumberOfIterationsRun"] == 1 else "es")
        say("%s (Maximum Number Of Iterations %d): merged per pass %s" % (name, count, per_pass))
        describe(name, result, legs, legs_scan)
        row.append(panel([(result, BLUE)], name, SIDE, TALL, ZOOM, legs))
        Delete(result)
    save_grid("passes", [row])


def outliers():
    say("--- outliers (the paper's Fig. 10): torus, 4 views, near outliers within 2 % of D")
    torus = SampleShape(Shape="Torus")
    view_dir = ([0.3, -1.0, 0.9], [0.0, 0.0, 1.0])
    top, bottom = [], []
    for percent in (5, 10, 15, 20):
        scan = VirtualScanner(Input=torus, NumberOfViews=4, Elevation=30,
                              TargetNumberOfPoints=30000, DepthNoise=0.001,
                              NearOutlierFraction=percent / 100.0, NearOutlierRange=0.02,
                              RandomSeed=2)
        # Repulsion off: the figures then measure the outlier handling alone. The underside of the
        # torus, which these views never see, is a band several support radii wide: with the
        # repulsion on the fronts run 8-10 passes and 27-37 % of the output ends beyond 1 % of D
        # (measured with the quadric-fit normals and the wake; "Wide holes" in the guide).
        result = IterativeConsolidation(Input=scan, EnableRepulsion=0)
        timed(result)
        values = computed(result)
        field = servermanager.Fetch(result).GetFieldData()
        removed = int(field.GetArray("PassOutliersRemoved").GetValue(0))
        kept = int(field.GetArray("PassParticles").GetValue(0))
        say("%d %% near outliers: %d of %d first-pass particles and %d input points removed "
            "as outliers" % (percent, removed, removed + kept, values["NumberOfOutlierPoints"]))
        describe("raw, %d %% near outliers" % percent, scan, torus, scan)
        describe("consolidated, %d %%" % percent, result, torus, scan)
        top.append(panel([(scan, ("IsOutlier", [GREY, RED, RED]))],
                         "%d %% near outliers" % percent, view_dir, (210, 180), 1.2, torus))
        bottom.append(panel([(result, BLUE)], "consolidated", view_dir, (210, 180), 1.2, torus))
        Delete(result)
        Delete(scan)
    save_grid("outliers", [top, bottom])


def thin_parts():
    say("--- thin-parts: eared head and fin, 2 views, 100k points, 2 % outliers, noise 0.2 %")
    rows = []
    for name, shape, camera in (("eared head", "Eared head", ([1.0, -0.7, 0.35], [0.0, 0.0, 1.0])),
                                ("fin", "Fin", ([1.0, -0.35, -0.25], [0.0, 0.0, 1.0]))):
        surface = SampleShape(Shape=shape)
        scan = VirtualScanner(Input=surface, NumberOfViews=2, TargetNumberOfPoints=100000,
                              DepthNoise=0.002, OutlierFraction=0.02, RandomSeed=1)
        describe("%s: raw scan" % name, scan, surface, scan)
        row = [panel([(scan, ("IsOutlier", [GREY, RED, RED]))], "%s: raw scan" % name, camera,
                     (260, 260), 1.2, surface)]
        for label, repulsion in (("no repulsion", 0), ("consolidated", 1)):
            result = IterativeConsolidation(Input=scan, EnableRepulsion=repulsion)
            timed(result)
            describe("%s, %s" % (name, label), result, surface, scan)
            row.append(panel([(result, BLUE)], label, camera, (260, 260), 1.2, surface))
            Delete(result)
        rows.append(row)
    save_grid("thin-parts", rows)


def undersides():
    say("--- undersides: chair, 4 views 20 degrees above, 100k points, 2 % outliers, noise 0.2 %")
    surface = SampleShape(Shape="Chair")
    scan = VirtualScanner(Input=surface, NumberOfViews=4, Elevation=20.0,
                          TargetNumberOfPoints=100000, DepthNoise=0.002, OutlierFraction=0.02,
                          RandomSeed=1)
    surface.UpdatePipeline()
    bounds = surface.GetDataInformation().GetBounds()
    diagonal = sum((bounds[2 * c + 1] - bounds[2 * c]) ** 2 for c in range(3)) ** 0.5
    # From below and aside: the seat's underside, which no view saw.
    camera = ([0.9, -0.7, -0.55], [0.0, 0.0, 1.0])
    describe("chair: raw scan", scan, surface, scan)
    row = [panel([(scan, ("IsOutlier", [GREY, RED, RED]))], "raw scan", camera, (260, 260), 1.2,
                 surface)]
    for label, closing in (("every fill kept", 0), ("consolidated", 1)):
        result = IterativeConsolidation(Input=scan, OnlyClosingFills=closing)
        timed(result)
        describe("chair, %s" % label, result, surface, scan)
        # Red: the points farther than 1 % of D from the true surface.
        distance = PointCloudQuality(Input=result, Reference=surface, RawScan=scan)
        off = PythonCalculator(Input=distance, ArrayName="OffSurface",
                               Expression="(abs(DistanceToSurface) > %r) * 1" % (0.01 * diagonal))
        row.append(panel([(off, ("OffSurface", [BLUE, RED]))], label, camera, (260, 260), 1.2,
                         surface))
        Delete(off)
        Delete(distance)
        Delete(result)
    save_grid("undersides", [row])


def frozen_case(name, surface, views, query, camera):
    """One row: the scan with the selected points black, consolidated without and with Frozen."""
    scan = VirtualScanner(Input=surface, NumberOfViews=views, TargetNumberOfPoints=30000,
                          DepthNoise=0.001, RandomSeed=4)
    # The recipe: select points of the input (here by a query, in the GUI with the mouse),
    # Extract Selection with Preserve Topology marks them with 1 in vtkInsidedness, and
    # Iterative Consolidation with Frozen Array Name = vtkInsidedness keeps them where they are.
    selected = SelectionQuerySource(ElementType="Point Data", QueryString=query)
    marked = ExtractSelection(Input=scan, Selection=selected, PreserveTopology=1)
    describe("%s: raw scan" % name, scan, surface, scan)
    results = []
    for label, source, array in (("free", scan, ""), ("selection Frozen", marked,
                                                      "vtkInsidedness")):
        result = IterativeConsolidation(Input=source, FrozenArrayName=array)
        timed(result)
        data = servermanager.Fetch(result)
        merged = data.GetFieldData().GetArray("PassMerged")
        per_pass = [int(merged.GetValue(i)) for i in range(merged.GetNumberOfTuples())]
        say("%s, %s: merged per pass %s, bounds %s" % (
            name, label, per_pass, " ".join("%.3f" % b for b in data.GetBounds())))
        describe("%s, %s" % (name, label), result, surface, scan)
        results.append((label, result))
    free = results[0][1]  # the largest: every panel frames it
    return [panel([(marked, ("vtkInsidedness", [GREY, BLACK]))], "scan, selection black",
                  camera, (260, 240), 1.1, free)] + [
        panel([(result, BLUE)], label, camera, (260, 240), 1.1, free) for label, result in results]


def frozen():
    say("--- frozen (the paper's Fig. 12): an open border stays where its data end, Frozen or not")
    # A square sheet 1 x 0.6 seen from one side: its border is open, and the data lie on one
    # side of it only, so the particles stay on the data there.
    sheet = Triangulate(Input=Plane(Origin=[-0.5, 0.0, -0.3], Point1=[0.5, 0.0, -0.3],
                                    Point2=[-0.5, 0.0, 0.3], XResolution=100, YResolution=60))
    save_grid("frozen", [
        frozen_case("sheet", sheet, 1, "(abs(points[:, 0]) > 0.45) | (abs(points[:, 2]) > 0.25)",
                    ([0.35, -1.0, 0.3], [0.0, 0.0, 1.0]))])


for name, make in (("before-after", before_after), ("passes", passes), ("outliers", outliers),
                   ("thin-parts", thin_parts), ("undersides", undersides), ("frozen", frozen)):
    if not args.only or name in args.only:
        del report[:]
        make()
        with open(os.path.join(args.out, "guide-%s.txt" % name), "w") as f:
            f.write("\n".join(report) + "\n")
