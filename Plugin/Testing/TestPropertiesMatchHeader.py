"""Check that the ParaView XML of the Error-Bounded Remesh filter mirrors the C++ header exactly.

    python3  TestPropertiesMatchHeader.py HEADER XML                  # header vs XML only
    python3  TestPropertiesMatchHeader.py HEADER XML --wrapped        # + the Python-wrapped class
    pvpython TestPropertiesMatchHeader.py HEADER XML --plugin PLUGIN  # + the proxy of the built plugin

From the header (Filters/vtkErrorBoundedRemesh.h) it reads every settable property: its type, its
default (the member initializer), its clamp range (vtkSetClampMacro) and whether its doc block says
"Expert:". It then requires of the XML: one property per setter with the same default, a range domain
equal to the clamp (an upper end of VTK_*_MAX is written as no max), an EnumerationDomain covering
exactly the enum range for enum-clamped ints, a BooleanDomain for bools, panel_visibility="advanced"
exactly for the expert knobs, a non-empty Documentation for every property, and an existing getter for
every information-only property. With --wrapped / --plugin the live defaults are compared as well.
"""
import math
import re
import sys
import xml.etree.ElementTree as ET

failures = []


def check(cond, msg):
    print(("ok:   " if cond else "FAIL: ") + msg)
    if not cond:
        failures.append(msg)


header_path, xml_path = sys.argv[1], sys.argv[2]
opts = sys.argv[3:]
header = open(header_path).read()

# ---- header ----------------------------------------------------------------------------------------
enum_values = {m.group(1): int(m.group(2)) for m in re.finditer(r"\b([A-Z_]+)\s*=\s*(\d+)\s*,?\s*///", header)}
open_max = {"VTK_DOUBLE_MAX", "VTK_FLOAT_MAX", "VTK_INT_MAX", "VTK_ID_MAX", "VTK_LONG_LONG_MAX"}


def value_of(token):
    token = token.strip()
    if token in open_max:
        return None
    if token in enum_values:
        return enum_values[token]
    return float(token)


props = {}  # name -> dict(type, lo, hi, enum, expert, default)
for m in re.finditer(r"vtkSet(Clamp)?Macro\(\s*(\w+)\s*,\s*(\w+)\s*(?:,\s*([^,]+?)\s*,\s*([^)]+?)\s*)?\)", header):
    name, ctype = m.group(2), m.group(3)
    doc_start = header.rfind("/**", 0, m.start())
    doc = header[doc_start:m.start()] if doc_start >= 0 else ""
    p = {"type": ctype, "expert": "Expert:" in doc, "lo": None, "hi": None, "enum": False}
    if m.group(1):
        lo_tok, hi_tok = m.group(4), m.group(5)
        p["enum"] = lo_tok.strip() in enum_values
        p["lo"], p["hi"] = value_of(lo_tok), value_of(hi_tok)
        p["hi_open"] = hi_tok.strip() in open_max
    props[name] = p
for name, p in props.items():
    m = re.search(r"^\s*(?:double|int|bool|vtkIdType)\s+%s\s*=\s*([^;]+);" % name, header, re.M)
    check(m is not None, "header: member %s has an initializer" % name)
    if m:
        tok = m.group(1).strip()
        p["default"] = {"true": 1.0, "false": 0.0}.get(tok, enum_values.get(tok))
        if p["default"] is None:
            p["default"] = float(tok)
getters = set(re.findall(r"vtkGetMacro\(\s*(\w+)\s*,", header))
check(len(props) >= 5, "header: found %d settable properties (%s)" % (len(props), ", ".join(sorted(props))))

# ---- XML -------------------------------------------------------------------------------------------
root = ET.parse(xml_path).getroot()
proxy = root.find("./ProxyGroup[@name='filters']/SourceProxy")
check(proxy is not None and proxy.get("class") == "vtkErrorBoundedRemesh", "XML: filters proxy of vtkErrorBoundedRemesh")
check(proxy.get("label") == "Error-Bounded Remesh", "XML: label 'Error-Bounded Remesh'")
check(proxy.find("./Hints/ShowInMenu[@category]") is not None, "XML: ShowInMenu with a category")
check(proxy.find("./InputProperty/DataTypeDomain/DataType[@value='vtkPolyData']") is not None,
      "XML: input domain vtkPolyData")
check((proxy.findtext("Documentation") or "").strip() != "", "XML: proxy documented")

xml_props = {}
for el in proxy:
    if not el.tag.endswith("Property"):
        continue
    name = el.get("name")
    check((el.findtext("Documentation") or "").strip() != "", "XML: %s documented" % name)
    if el.get("information_only") == "1":
        cmd = el.get("command", "")
        check(cmd.startswith("Get") and cmd[3:] in getters, "XML: information property %s has getter %s in header" % (name, cmd))
        continue
    if el.tag == "InputProperty":
        continue
    xml_props[name] = el

check(set(xml_props) == set(props), "XML: property set equals header setters (missing %s, extra %s)"
      % (sorted(set(props) - set(xml_props)), sorted(set(xml_props) - set(props))))

for name, p in sorted(props.items()):
    el = xml_props.get(name)
    if el is None:
        continue
    check(el.get("command") == "Set" + name, "%s: command Set%s" % (name, name))
    want_tag = {"double": "DoubleVectorProperty", "int": "IntVectorProperty", "bool": "IntVectorProperty",
                "vtkIdType": "IdTypeVectorProperty"}[p["type"]]
    check(el.tag == want_tag, "%s: %s (is %s)" % (name, want_tag, el.tag))
    xml_default = float(el.get("default_values"))
    check(xml_default == p["default"], "%s: default %s == header %s" % (name, el.get("default_values"), p["default"]))
    advanced = el.get("panel_visibility") == "advanced"
    check(advanced == p["expert"], "%s: advanced=%s matches 'Expert:' in header doc" % (name, advanced))
    if p["type"] == "bool":
        check(el.find("BooleanDomain") is not None, "%s: BooleanDomain" % name)
    elif p["enum"]:
        vals = sorted(int(e.get("value")) for e in el.findall("EnumerationDomain/Entry"))
        check(vals == list(range(int(p["lo"]), int(p["hi"]) + 1)), "%s: EnumerationDomain %s covers [%s, %s]"
              % (name, vals, p["lo"], p["hi"]))
    elif p["type"] in ("double", "int") and p["lo"] is not None:
        dom = el.find("DoubleRangeDomain" if p["type"] == "double" else "IntRangeDomain")
        check(dom is not None, "%s: range domain present" % name)
        if dom is not None:
            check(float(dom.get("min")) == p["lo"], "%s: domain min %s == clamp %s" % (name, dom.get("min"), p["lo"]))
            if p.get("hi_open"):
                check(dom.get("max") is None, "%s: open upper end (clamp VTK_*_MAX), no max" % name)
            else:
                check(dom.get("max") is not None and float(dom.get("max")) == p["hi"],
                      "%s: domain max %s == clamp %s" % (name, dom.get("max"), p["hi"]))
    elif p["type"] == "vtkIdType":
        # ParaView has no range domain for IdType properties; the clamp acts in the setter.
        check(p["lo"] == 0 and p.get("hi_open", False), "%s: header clamp is [0, VTK_ID_MAX]" % name)

# ---- live objects ----------------------------------------------------------------------------------
if "--wrapped" in opts:
    from errorboundedremesh import vtkErrorBoundedRemesh
    f = vtkErrorBoundedRemesh()
    for name, p in sorted(props.items()):
        got = float(getattr(f, "Get" + name)())
        check(got == p["default"], "wrapped: Get%s() = %s == header default %s" % (name, got, p["default"]))
        if p["lo"] is not None and p["type"] != "bool":
            setter = getattr(f, "Set" + name)
            cast = float if p["type"] == "double" else int
            setter(cast(p["lo"] - 1))
            check(float(getattr(f, "Get" + name)()) == p["lo"], "wrapped: Set%s below range clamps to %s" % (name, p["lo"]))
            if p["hi"] is not None:
                setter(cast(p["hi"] + 1))
                check(float(getattr(f, "Get" + name)()) == p["hi"], "wrapped: Set%s above range clamps to %s" % (name, p["hi"]))
if "--plugin" in opts:
    plugin = opts[opts.index("--plugin") + 1]
    from paraview import simple
    simple.LoadPlugin(plugin, remote=False, ns=globals())
    src = simple.Sphere()
    r = globals()["ErrorBoundedRemesh"](Input=src)
    for name, p in sorted(props.items()):
        got = float(r.SMProxy.GetProperty(name).GetElement(0))
        check(got == p["default"], "proxy: %s = %s == header default %s" % (name, got, p["default"]))
    simple.Delete(r)
    simple.Delete(src)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
