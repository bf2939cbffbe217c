"""pvpython test: the server-manager XML of every proxy against the C++ class it drives.

For each proxy of Plugin/*.xml, with a fresh VTK object from the Python wrapping:
- every command (Set..., Get..., SetInputConnection port, output port) exists on the class;
- every XML default equals what the fresh object returns (ParaView's own files drift here);
- both ends of every range domain, every enumeration entry and both boolean values survive the
  class's clamp, so the panel never offers a value the filter silently changes;
- every property has documentation and a domain, every proxy shows in the "Point Cloud
  Consolidation" menu, property groups and decorators name existing properties.

Run by ctest as: pvpython TestPluginXML.py <Plugin source dir> (with the wrapped package on
PYTHONPATH). No plugin is loaded: this checks the files against the classes.
"""
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

import pointcloudconsolidation

CATEGORY = "Point Cloud Consolidation"
VECTOR_TAGS = ("IntVectorProperty", "DoubleVectorProperty", "IdTypeVectorProperty")
DOMAIN_TAGS = ("IntRangeDomain", "DoubleRangeDomain", "BooleanDomain", "EnumerationDomain",
               "ArrayListDomain", "FileListDomain")

failures = []


def fail(proxy, prop, message):
    failures.append("%s.%s: %s" % (proxy, prop, message))


def same(a, b):
    """Values compare equal as the XML spells them (bools as ints, None as the empty string)."""
    if a is None:
        a = ""
    if b is None:
        b = ""
    if isinstance(a, str) or isinstance(b, str):
        return str(a) == str(b)
    a, b = float(a), float(b)
    return a == b or math.isclose(a, b, rel_tol=1e-12, abs_tol=0.0)


def as_tuple(value):
    return tuple(value) if isinstance(value, (tuple, list)) else (value,)


def parse_default(element, kind):
    text = element.get("default_values")
    if text is None:
        return None
    if element.tag == "StringVectorProperty":
        return (text,)
    words = text.split()
    return tuple(float(w) if element.tag == "DoubleVectorProperty" else int(w) for w in words)


def fresh(cls_name):
    cls = getattr(pointcloudconsolidation, cls_name, None)
    return cls() if cls is not None else None


def check_round_trip(proxy, name, cls_name, setter, getter, value, n):
    """Sets value on a fresh object; the class must keep it (no clamp, no rejection)."""
    obj = fresh(cls_name)
    args = (value,) * n
    getattr(obj, setter)(*args)
    got = as_tuple(getattr(obj, getter)())
    if not all(same(g, value) for g in got):
        fail(proxy, name, "the domain offers %r but %s keeps %r" % (value, cls_name, got))


def check_proxy(group, proxy):
    name = proxy.get("name")
    cls_name = proxy.get("class")
    obj = fresh(cls_name)
    if obj is None:
        fail(name, "-", "class %s is not in the wrapped module" % cls_name)
        return
    hints = proxy.find("Hints")
    menu = hints.find("ShowInMenu") if hints is not None else None
    if menu is None or menu.get("category") != CATEGORY:
        fail(name, "-", 'no <ShowInMenu category="%s"/>' % CATEGORY)
    doc = proxy.find("Documentation")
    if doc is None or not (doc.text or "").strip() or not doc.get("short_help"):
        fail(name, "-", "no documentation with a short_help")

    names = set()
    for prop in proxy:
        if prop.tag == "InputProperty":
            names.add(prop.get("name"))
            port = int(prop.get("port_index", "0"))
            if port >= obj.GetNumberOfInputPorts():
                fail(name, prop.get("name"), "input port %d does not exist" % port)
            if prop.find("Documentation") is None:
                fail(name, prop.get("name"), "no documentation")
            continue
        if prop.tag == "OutputPort":
            if int(prop.get("index")) >= obj.GetNumberOfOutputPorts():
                fail(name, prop.get("name"), "output port does not exist")
            continue
        if not prop.tag.endswith("VectorProperty"):
            continue
        pname = prop.get("name")
        names.add(pname)
        command = prop.get("command")
        doc = prop.find("Documentation")
        if doc is None or not (doc.text or "").strip():
            fail(name, pname, "no documentation")
        if not hasattr(obj, command):
            fail(name, pname, "%s has no method %s" % (cls_name, command))
            continue
        if prop.get("information_only") == "1":
            continue
        getter = "Get" + command[3:]
        if not command.startswith("Set") or not hasattr(obj, getter):
            fail(name, pname, "%s has no %s to check the default against" % (cls_name, getter))
            continue
        if not any(prop.find(tag) is not None for tag in DOMAIN_TAGS):
            fail(name, pname, "no domain")
        n = int(prop.get("number_of_elements", "1"))
        default = parse_default(prop, n)
        actual = as_tuple(getattr(fresh(cls_name), getter)())
        if default is None:
            if prop.tag != "StringVectorProperty" or prop.find("FileListDomain") is None:
                fail(name, pname, "no default_values")
        elif len(default) != len(actual) or not all(same(d, a) for d, a in zip(default, actual)):
            fail(name, pname, "XML default %r but %s() of a fresh %s gives %r"
                 % (default, getter, cls_name, actual))

        for tag in ("IntRangeDomain", "DoubleRangeDomain"):
            domain = prop.find(tag)
            if domain is None:
                continue
            convert = float if tag == "DoubleRangeDomain" else int
            for end in ("min", "max"):
                if domain.get(end) is not None:
                    check_round_trip(name, pname, cls_name, command, getter,
                                     convert(domain.get(end)), n)
        enum = prop.find("EnumerationDomain")
        if enum is not None:
            for entry in enum.findall("Entry"):
                check_round_trip(name, pname, cls_name, command, getter,
                                 int(entry.get("value")), n)
        if prop.find("BooleanDomain") is not None:
            for value in (0, 1):
                check_round_trip(name, pname, cls_name, command, getter, value, n)

    for prop in proxy.iter():
        if prop.tag == "PropertyGroup":
            for member in prop.findall("Property"):
                if member.get("name") not in names:
                    fail(name, member.get("name"), "a property group names no such property")
        if prop.tag == "PropertyWidgetDecorator" and prop.get("property") not in names:
            fail(name, prop.get("property"), "a decorator names no such property")


def main():
    files = sorted(glob.glob(os.path.join(sys.argv[1], "*.xml")))
    assert files, "no XML files in %s" % sys.argv[1]
    classes = set()
    for path in files:
        root = ET.parse(path).getroot()
        proxies = [(g.get("name"), p) for g in root for p in g if p.tag == "SourceProxy"]
        if len(proxies) != 1:
            failures.append("%s: %d proxies (one file per filter)" % (path, len(proxies)))
        for group, proxy in proxies:
            # The file is named after the proxy, and the proxy after its class.
            if os.path.basename(path) != proxy.get("name") + ".xml":
                failures.append("%s holds %s" % (path, proxy.get("name")))
            if proxy.get("class") != "vtk" + proxy.get("name"):
                failures.append("%s drives %s" % (proxy.get("name"), proxy.get("class")))
            classes.add(proxy.get("class"))
            check_proxy(group, proxy)
    # Every algorithm of the module has a proxy (the writer and the utilities are no filters).
    wrapped = {n for n in dir(pointcloudconsolidation) if n.startswith("vtk")}
    missing = wrapped - classes - {"vtkPointCloudUtilities", "vtkPointCloudWriter"}
    if missing:
        failures.append("classes without a proxy: %s" % sorted(missing))
    if failures:
        print("\n".join(failures))
        sys.exit(1)
    print("plugin XML OK: %d proxies agree with their classes" % len(classes))


main()
