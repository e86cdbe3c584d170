"""The ParaView proxies of Plugin/LaplacianPyramid.xml are complete: ParaView builds each filter's help page from
the <Documentation> elements, so every proxy documents itself (short_help, long_help and text) and every property;
every filter sits in the "Laplacian Pyramid" menu; property groups name existing properties; the properties
hidden as advanced are exactly the rarely used ones listed below; array selections use an input-array domain; and
every filter class of the VTK module has a proxy. A proxy with base_proxygroup/base_proxyname is checked with what
it inherits: the base's properties and property groups beside its own (a property defined in both fails: ParaView
keeps the base's), the base's hints where it has none. Plain Python (no ParaView needed):

    /usr/bin/python3 Testing/Python/test_plugin_xml.py [Plugin/LaplacianPyramid.xml]

With LPS_PLUGIN_HELP set to the build's Plugin/paraview_help folder it also checks that a help page was generated
for every proxy.
"""
import os
import re
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PROPERTY_TAGS = {"IntVectorProperty", "DoubleVectorProperty", "IdTypeVectorProperty", "StringVectorProperty",
                 "InputProperty", "ProxyProperty"}

# The decision of what is "advanced": the paper-reading switches, the absolute overrides and the knobs of the
# numerics. A change to this table is a change to the GUI: make it on purpose.
ADVANCED = {
    "LaplacianPyramidSignature": {"Sigma", "GaussianWeights", "LaplacianWeights", "OutputDeltaCoordinates",
                                  "RobustNumberOfLevels", "RobustDiffusionFactor", "RobustHoleCapPerimeter"},
    "HeatKernelSignature": set(),
    "WaveKernelSignature": set(),
    "ContextSignature": {"RobustNumberOfScales", "RobustDiffusionFactor", "RobustBands", "RobustCoarseSpacing",
                         "RobustHandedness", "RobustHandednessWeight", "RobustHoleCapPerimeter"},
    "LabelSwopSegmentation": {"SelectInputArray", "Sigma", "ExemplarMode", "MergeCriterion", "CreaseWeight", "CreaseFactor",
                              "ShortCutExponent",
                              "BoundarySmoothness", "Level"},
    "SignatureMatcher": {"SourcePointIds", "IncludeSource", "MirrorHandedness"},
    "SignatureCurves": set(),
    "BestViewSelector": {"ArrayComponent", "Exhaustive", "NumberOfSeedViews", "ImageSize", "ViewAngle", "SearchTolerance",
                         "ReferenceUp"},
    "OFFMeshReader": set(),
    "ExpatSafeXMLPolyDataReader": set(),
}
# Filter classes of the module without a proxy of their own.
NO_PROXY = {"vtkSpectralSignatureFilter",  # the common base of the HKS and WKS filters
            # ParaView has readers of its own for these formats; a second proxy for .ply and .stl would make it ask
            # which reader to use at every open. The class is for Python and the CLI.
            "vtkMeshFileReader",
            # not a filter: the thread policy the plugin applies when it loads
            "vtkLaplacianPyramidThreading",
            # ParaView's File > Save Data has its own .vtp writer; the fast one is for Python and the CLI
            "vtkFastXMLPolyDataWriter"}


def text_of(documentation):
    return " ".join("".join(documentation.itertext()).split()) if documentation is not None else ""


# Groups of proxies that exist only to be inherited (not in any menu, not checked on their own).
BASE_GROUPS = {"lps_internal_filters"}


def inherited(proxy, definitions, failures):
    """The proxy as ParaView builds it: its base's children (recursively) and its own. ParaView keeps the base's
    property when both define one of the same name (with a warning), so that is a failure here; the proxy's own
    Documentation and Hints replace the base's."""
    group, name = proxy.get("base_proxygroup"), proxy.get("base_proxyname")
    if not group:
        return proxy
    base = inherited(definitions[(group, name)], definitions, failures)
    merged = ET.Element(proxy.tag, dict(proxy.attrib))
    base_properties = {child.get("name") for child in base if child.tag in PROPERTY_TAGS}
    own_tags = {child.tag for child in proxy}
    for child in base:
        if child.tag in ("Documentation", "Hints") and child.tag in own_tags:
            continue
        merged.append(child)
    for child in proxy:
        if child.tag in PROPERTY_TAGS and child.get("name") in base_properties:
            failures.append(f"{proxy.get('name')}.{child.get('name')}: also defined by its base {name}; ParaView "
                            "would keep the base's")
            continue
        merged.append(child)
    return merged


def check_proxy(group, proxy, failures):
    name = proxy.get("name")
    where = f"{group}/{name}"
    if not proxy.get("label"):
        failures.append(f"{where}: no label (the menu entry)")
    doc = proxy.find("Documentation")
    if doc is None or not doc.get("short_help") or not doc.get("long_help") or not text_of(doc):
        failures.append(f"{where}: Documentation needs short_help, long_help and a description")
    hints = proxy.find("Hints")
    if group == "filters":
        menu = hints.find("ShowInMenu") if hints is not None else None
        if menu is None or menu.get("category") != "Laplacian Pyramid":
            failures.append(f"{where}: not in the 'Laplacian Pyramid' menu category (Hints/ShowInMenu)")
    elif group == "sources" and (hints is None or hints.find("ReaderFactory") is None):
        failures.append(f"{where}: a source that is not a reader should be in the menu too")

    properties = {p.get("name"): p for p in proxy if p.tag in PROPERTY_TAGS}
    input_domains = {d.get("name") for p in properties.values() if p.tag == "InputProperty"
                     for d in p.findall("InputArrayDomain")}
    for pname, prop in properties.items():
        if not text_of(prop.find("Documentation")):
            failures.append(f"{where}.{pname}: no Documentation")
        for domain in prop.findall("ArrayListDomain"):
            if domain.get("input_domain_name") not in input_domains:
                failures.append(f"{where}.{pname}: its ArrayListDomain names no InputArrayDomain of the input")
    advanced = {n for n, p in properties.items() if p.get("panel_visibility") == "advanced"}
    if name not in ADVANCED:
        failures.append(f"{where}: add it to the ADVANCED table of this test")
    elif advanced != ADVANCED[name]:
        failures.append(f"{where}: advanced properties {sorted(advanced)}, expected {sorted(ADVANCED[name])}")

    grouped = set()
    for pgroup in proxy.findall("PropertyGroup"):
        for member in pgroup.findall("Property"):
            if member.get("name") not in properties:
                failures.append(f"{where}: PropertyGroup '{pgroup.get('label')}' names unknown {member.get('name')}")
            grouped.add(member.get("name"))
    if group == "filters":
        loose = {n for n, p in properties.items()
                 if p.tag != "InputProperty" and p.get("panel_visibility") != "never"} - grouped
        if loose:
            failures.append(f"{where}: properties outside any PropertyGroup: {sorted(loose)}")
    return proxy.get("class")


def main():
    xml_path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "Plugin", "LaplacianPyramid.xml")
    tree = ET.parse(xml_path)
    failures, classes, names = [], set(), []
    definitions = {(group.get("name"), proxy.get("name")): proxy
                   for group in tree.getroot().findall("ProxyGroup") for proxy in group if proxy.tag.endswith("Proxy")}
    for (group, name), proxy in definitions.items():
        base = (proxy.get("base_proxygroup"), proxy.get("base_proxyname"))
        if base[0] and base not in definitions:
            failures.append(f"{group}/{name}: its base {base[0]}/{base[1]} is not defined here")
            continue
        if group in BASE_GROUPS:
            continue
        classes.add(check_proxy(group, inherited(proxy, definitions, failures), failures))
        names.append((group, name))

    # Every filter class of the modules has a proxy.
    listed = set()
    for module in ("Filters", "BestView"):
        cmake = open(os.path.join(ROOT, module, "CMakeLists.txt")).read()
        listed |= set(re.findall(r"^\s+(vtk\w+)\s*$", cmake.split("SOURCES")[0], re.MULTILINE))
    missing = listed - classes - NO_PROXY
    if missing:
        failures.append(f"classes of Filters/ and BestView/ without a proxy: {sorted(missing)}")

    help_dir = os.environ.get("LPS_PLUGIN_HELP")
    if help_dir and os.path.isdir(help_dir):
        for group, name in names:
            page = os.path.join(help_dir, f"{group}.{name}.html")
            if not os.path.exists(page):
                failures.append(f"no generated help page {page}")

    for failure in failures:
        print("FAIL", failure)
    if failures:
        return 1
    print(f"plugin XML ok: {len(names)} proxies documented, in the menu, grouped"
          + (f"; help pages in {help_dir}" if help_dir and os.path.isdir(help_dir) else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
