"""The ParaView proxies' default values are the filters' own: for every property of Plugin/LaplacianPyramid.xml
with a setter and default_values, the getter of a new filter returns the same value. The XML restates each default
(ParaView reads them there); this keeps the two from drifting apart."""
import os
import sys
import xml.etree.ElementTree as ET

import lps

HERE = os.path.dirname(os.path.abspath(__file__))
XML = os.path.join(HERE, "..", "..", "Plugin", "LaplacianPyramid.xml")

checked, problems = 0, []
for proxy in ET.parse(XML).iter():
    name = proxy.get("class")
    if not name or not hasattr(lps, name):
        continue
    instance = getattr(lps, name)()
    for prop in proxy:
        command, defaults = prop.get("command"), prop.get("default_values")
        if prop.tag not in ("IntVectorProperty", "DoubleVectorProperty") or not command or defaults is None:
            continue
        if not command.startswith("Set") or prop.get("information_only") == "1":
            continue
        getter = getattr(instance, "Get" + command[3:], None)
        if getter is None:
            problems.append("%s.%s: no getter" % (name, command[3:]))
            continue
        value = getter()
        got = [float(v) for v in value] if isinstance(value, (tuple, list)) else [float(value)]
        want = [float(v) for v in defaults.split()]
        checked += 1
        if len(got) != len(want) or any(abs(a - b) > 1e-12 * max(1.0, abs(b)) for a, b in zip(got, want)):
            problems.append("%s.%s: XML %s, filter %s" % (name, command[3:], want, got))

if problems or checked < 40:
    print("checked %d properties; differences:\n  %s" % (checked, "\n  ".join(problems)))
    sys.exit(1)
print("plugin defaults ok: %d properties agree with their filters" % checked)
