"""pvpython test: the plugin loads and its proxies run as a pipeline with correct figures.

- LoadPlugin makes every proxy of Plugin/*.xml visible to paraview.simple;
- Sample Shape -> Virtual Scanner (a 25k-point scan of the sphere, 1 % outliers) -> Iterative
  Consolidation -> Point Cloud Quality: the consolidated points are closer to the sphere, far more
  uniform and fill part of the holes, with vertex cells and normals; the particles port too;
- every property of every proxy is set to a value other than its default and read back, from the
  proxy and from the VTK object it drives (so each XML command reaches the right method);
- bad values are refused with a message: an unknown enumeration text, an unknown property, and a
  Frozen array that the input lacks (the filter's error, caught, and an empty output);
- the Frozen recipe: Extract Selection with Preserve Topology marks points in vtkInsidedness, and
  the particles drawn from them stay exactly where the input points are;
- File > Open offers the reader for .vtp and .vtu, and it reads the raw appended data that
  ParaView writes.

Run by ctest as: pvpython TestPluginProxies.py <plugin.so> <Plugin source dir> <output dir>
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET

from paraview.simple import *  # noqa: F403 (the ParaView idiom)
from paraview import servermanager
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

# The wrapped classes: the VTK objects behind the proxies then come to Python as what they are.
import pointcloudconsolidation  # noqa: F401

LoadPlugin(sys.argv[1], remote=False, ns=globals())


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


def quality(points, reference, raw):
    q = PointCloudQuality(Input=points, Reference=reference, RawScan=raw)
    q.UpdatePipeline()
    figures = servermanager.Fetch(q)
    Delete(q)
    return figures


# --- the pipeline -------------------------------------------------------------------------------
shape = SampleShape(Shape="Sphere")
scan = VirtualScanner(Input=shape, TargetNumberOfPoints=25000, DepthNoise=0.002,
                      OutlierFraction=0.01, RandomSeed=3)
consolidated = IterativeConsolidation(Input=scan)
consolidated.UpdatePipeline()

points = servermanager.Fetch(scan)
n = points.GetNumberOfPoints()
assert abs(n - 25000 * 1.01) < 0.05 * 25000, n
assert points.GetNumberOfVerts() == n, "scan output must carry vertex cells to render"

out = servermanager.Fetch(consolidated)
m = out.GetNumberOfPoints()
assert m > 0.5 * n, m
assert out.GetNumberOfVerts() == m, "consolidated output must render as points"
assert out.GetPointData().GetNormals() is not None, "normals for Point Gaussian / Glyph"
for name in ("Inserted", "Iteration"):
    assert out.GetPointData().GetArray(name) is not None, name
particles = servermanager.Fetch(consolidated, idx=1)
assert 0 < particles.GetNumberOfPoints() < m, particles.GetNumberOfPoints()
assert particles.GetNumberOfVerts() == particles.GetNumberOfPoints()
assert particles.GetPointData().GetArray("Alive") is not None

# The computed values come back as information properties.
consolidated.UpdatePropertyInformation()
h = consolidated.GetProperty("ComputedSupportRadius").GetData()
passes = consolidated.GetProperty("NumberOfIterationsRun").GetData()
removed = consolidated.GetProperty("NumberOfOutlierPoints").GetData()
assert 0.01 < h < 0.5, h  # a few particle spacings on a sphere of radius 1
assert 2 <= passes <= 10, passes
assert 0.3 * 0.01 * 25000 < removed < 2 * 0.01 * 25000, removed

raw = quality(scan, shape, scan)
cons = quality(consolidated, shape, scan)
# Measured on this scan: median distance 0.00097 -> 0.00028 of the diagonal, nearest-neighbour CV
# 1.41 -> 0.18, hole fill 0 -> 0.26, largest distance 0.21 (box outliers) -> 0.04.
assert field(cons, "AccuracyMedian") < 0.5 * field(raw, "AccuracyMedian"), \
    (field(cons, "AccuracyMedian"), field(raw, "AccuracyMedian"))
assert field(cons, "UniformityCV") < 0.3, field(cons, "UniformityCV")
assert field(cons, "HoleFill") > 0.15, field(cons, "HoleFill")
assert field(cons, "AccuracyMax") < 0.5 * field(raw, "AccuracyMax"), field(cons, "AccuracyMax")
assert field(cons, "Completeness01") > field(raw, "Completeness01")
print("consolidated: %d -> %d points, %d passes, h %.4f, median %.5f -> %.5f, CV %.2f -> %.2f, "
      "hole fill %.2f" % (n, m, passes, h, field(raw, "AccuracyMedian"),
                          field(cons, "AccuracyMedian"), field(raw, "UniformityCV"),
                          field(cons, "UniformityCV"), field(cons, "HoleFill")))

# --- every proxy is there, every property sets and reads back ----------------------------------
proxies = []
for path in sorted(glob.glob(os.path.join(sys.argv[2], "*.xml"))):
    for group in ET.parse(path).getroot():
        for proxy in group:
            if proxy.tag == "SourceProxy":
                proxies.append((group.get("name"), proxy))
assert len(proxies) >= 11, len(proxies)


def other_value(prop):
    """A value in the property's domain that differs from its default."""
    default = prop.get("default_values", "")
    n = int(prop.get("number_of_elements", "1"))
    enum = prop.find("EnumerationDomain")
    if enum is not None:
        entries = [(e.get("value"), e.get("text")) for e in enum.findall("Entry")]
        value, text = next((v, t) for v, t in entries if v != default)
        return text, int(value)
    if prop.find("BooleanDomain") is not None:
        value = 1 - int(default)
        return value, value
    if prop.tag == "StringVectorProperty":
        value = "/tmp/scan.xyz" if prop.find("FileListDomain") is not None else "Marked"
        return value, value
    rng = prop.find("IntRangeDomain")
    if rng is None:
        rng = prop.find("DoubleRangeDomain")
    is_int = prop.tag == "IntVectorProperty"
    low = float(rng.get("min", "0"))
    high = float(rng.get("max", str(max(10.0, 4 * abs(float(default.split()[0]))))))
    value = low + 0.375 * (high - low)
    value = int(round(value)) if is_int else value
    if str(value) == default.split()[0] or value == float(default.split()[0]):
        value = value + 1 if is_int else 0.5 * (value + low)
    values = [value + i for i in range(n)] if n > 1 else value
    return values, values


checked = 0
for group, xml in proxies:
    name = xml.get("name")
    # By XML name (paraview.simple names the functions after the labels).
    proxy = servermanager._getPyProxy(servermanager.ProxyManager().NewProxy(group, name))
    assert proxy is not None, name
    vtk_object = proxy.GetClientSideObject()
    for prop in xml:
        if not prop.tag.endswith("VectorProperty") or prop.get("information_only") == "1":
            continue
        pname = prop.get("name")
        value, expected = other_value(prop)
        setattr(proxy, pname, value)
        proxy.UpdateVTKObjects()
        back = getattr(proxy, pname)
        back = list(back) if prop.get("number_of_elements", "1") != "1" else back
        assert back == value or (isinstance(value, float) and abs(back - value) < 1e-12), \
            "%s.%s: set %r, read %r" % (name, pname, value, back)
        getter = getattr(vtk_object, "Get" + prop.get("command")[3:])
        got = getter()
        got = list(got) if isinstance(got, tuple) else got
        assert got == expected or (isinstance(got, float) and abs(got - expected) < 1e-12), \
            "%s.%s: the VTK object holds %r, not %r" % (name, pname, got, expected)
        checked += 1
print("%d properties of %d proxies set and read back" % (checked, len(proxies)))
assert "PointCloudReader" in dir(servermanager.sources)

# --- bad values are refused with a message ------------------------------------------------------
try:
    consolidated.OutputMode = "Sideways"
    raise AssertionError("an unknown enumeration text was accepted")
except ValueError as error:
    assert "Sideways is not a valid value" in str(error), error
try:
    consolidated.NumberOfPasses = 3
    raise AssertionError("an unknown property was accepted")
except AttributeError as error:
    assert "does not exist" in str(error), error

# The filter itself refuses a Frozen array the input does not have: its message, an empty output.
messages = []


@calldata_type(VTK_STRING)
def record(caller, event, text):
    messages.append(text)


algorithm = consolidated.GetClientSideObject()
observer = algorithm.AddObserver("ErrorEvent", record)
consolidated.FrozenArrayName = "NoSuchArray"
consolidated.UpdatePipeline()
algorithm.RemoveObserver(observer)
assert any("NoSuchArray" in (text or "") and "names no point array" in (text or "")
           for text in messages), messages
assert servermanager.Fetch(consolidated).GetNumberOfPoints() == 0
Delete(consolidated)

# --- the Frozen recipe: Extract Selection with Preserve Topology -> vtkInsidedness --------------
small = VirtualScanner(Input=shape, TargetNumberOfPoints=6000, DepthNoise=0.002, RandomSeed=5)
ids = []
for i in range(0, 6000, 3):  # a third of the points, as a selection would mark them
    ids += [0, i]
selection = IDSelectionSource(IDs=ids, FieldType="POINT")
marked = ExtractSelection(Input=small, Selection=selection, PreserveTopology=1)
frozen = IterativeConsolidation(Input=marked, FrozenArrayName="vtkInsidedness",
                                MaximumNumberOfIterations=2)
frozen.UpdatePipeline()
inputs = servermanager.Fetch(small)
known = {inputs.GetPoint(i) for i in range(inputs.GetNumberOfPoints())}
final = servermanager.Fetch(frozen, idx=1)
flags = final.GetPointData().GetArray("Frozen")
assert flags is not None
stay = [i for i in range(final.GetNumberOfPoints()) if flags.GetValue(i)]
assert len(stay) > 0.2 * final.GetNumberOfPoints(), (len(stay), final.GetNumberOfPoints())
moved = [i for i in stay if final.GetPoint(i) not in known]
assert not moved, "%d frozen particles moved" % len(moved)
print("frozen recipe: %d of %d particles frozen, none moved" % (len(stay), final.GetNumberOfPoints()))

# --- File > Open offers the reader for .vtp and .vtu, and it reads what ParaView writes ----------
# ParaView writes raw appended data, which ParaView 5.11's own XML readers cannot read with expat's
# reparse deferral (Debian 12's libexpat1 2.5.0-1+deb12u2 and later).
output_dir = sys.argv[3]
factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
types = factory.GetSupportedFileTypes(servermanager.ActiveConnection.Session).split(";;")
ours = [t for t in types if t.startswith("Point Cloud Files")]
assert len(ours) == 1 and "*.vtp" in ours[0] and "*.vtu" in ours[0], ours
for extension in (".vtp", ".vtu"):
    path = os.path.join(output_dir, "plugin_scan" + extension)
    data = small if extension == ".vtp" else MergeBlocks(Input=small)
    SaveData(path, proxy=data)
    with open(path, "rb") as f:
        assert b'<AppendedData encoding="raw">' in f.read(), path
    cloud = PointCloudReader(FileName=path)
    cloud.UpdatePipeline()
    read = servermanager.Fetch(cloud)
    assert read.GetNumberOfPoints() == inputs.GetNumberOfPoints(), read.GetNumberOfPoints()
    assert read.GetNumberOfVerts() == inputs.GetNumberOfPoints()
    assert all(read.GetPoint(i) == inputs.GetPoint(i) for i in range(0, read.GetNumberOfPoints(), 7))
    Delete(cloud)
print("File > Open offers the reader for .vtp and .vtu; %d points read back" % inputs.GetNumberOfPoints())
print("plugin proxies OK")
