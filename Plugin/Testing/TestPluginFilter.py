"""pvpython/pvbatch test: load the built plugin, run Error-Bounded Remesh on a source, fetch the
output and assert the guarantees.

    pvpython TestPluginFilter.py PLUGIN.so

Input: Sphere source with ThetaResolution 32, PhiResolution 8 (pole triangles near 11 degrees).
Checks: the proxy exists under the label's name, the output is triangles with the MinimumAngle and
ApproximationError cell arrays, every angle recomputed from the fetched points is >= the target when
the filter reports it reached (ReachedMinimumAngle information property and field data agree), and
every certified cell error is within the absolute bound (0.002 x bounding-box diagonal).
"""
import math
import sys

from paraview.simple import LoadPlugin, Sphere, Delete
from paraview import servermanager

failures = []


def check(cond, msg):
    print(("ok:   " if cond else "FAIL: ") + msg)
    if not cond:
        failures.append(msg)


LoadPlugin(sys.argv[1], remote=False, ns=globals())
check("ErrorBoundedRemesh" in globals(), "plugin defines ErrorBoundedRemesh()")

src = Sphere(ThetaResolution=32, PhiResolution=8, Radius=1.0)
remesh = ErrorBoundedRemesh(Input=src)  # noqa: F821 (defined by LoadPlugin)
remesh.MinimumAngle = 30.0
remesh.MaximumHausdorffDistance = 0.002
remesh.HausdorffDistanceMode = "Relative to bounding-box diagonal"
remesh.UpdatePipeline()
remesh.UpdatePropertyInformation()

inp = servermanager.Fetch(src)
out = servermanager.Fetch(remesh)
check(out is not None and out.GetNumberOfCells() > 0, "fetched output has cells")
cd = out.GetCellData()
ma, ae = cd.GetArray("MinimumAngle"), cd.GetArray("ApproximationError")
check(ma is not None, "MinimumAngle cell array")
check(ae is not None, "ApproximationError cell array")


def min_angle(pd, c):
    ids = pd.GetCell(c).GetPointIds()
    p = [pd.GetPoint(ids.GetId(i)) for i in range(3)]
    best = 180.0
    for i in range(3):
        a, b, d = p[i], p[(i + 1) % 3], p[(i + 2) % 3]
        u = [b[k] - a[k] for k in range(3)]
        v = [d[k] - a[k] for k in range(3)]
        cs = sum(u[k] * v[k] for k in range(3)) / math.sqrt(sum(x * x for x in u) * sum(x * x for x in v))
        best = min(best, math.degrees(math.acos(max(-1.0, min(1.0, cs)))))
    return best


check(all(out.GetCell(c).GetNumberOfPoints() == 3 for c in range(out.GetNumberOfCells())), "all triangles")
in_min = min(min_angle(inp, c) for c in range(inp.GetNumberOfCells()))
out_min = min(min_angle(out, c) for c in range(out.GetNumberOfCells()))
b = inp.GetBounds()
diag = math.sqrt(sum((b[2 * i + 1] - b[2 * i]) ** 2 for i in range(3)))
bound = 0.002 * diag
reached = int(remesh.GetPropertyValue("ReachedMinimumAngle"))
fd = out.GetFieldData()
print("input min %.3f, output min %.3f, reached %d, bound %.6g, info bound %.6g" % (
    in_min, out_min, reached, bound, remesh.GetPropertyValue("AbsoluteErrorBound")))
check(in_min < 15.0, "input has bad triangles")
check(abs(remesh.GetPropertyValue("AbsoluteErrorBound") - bound) <= 1e-9 * diag, "AbsoluteErrorBound = 0.002 x diagonal")
fd_min = fd.GetArray("AchievedMinimumAngle")
check(fd_min is not None and abs(fd_min.GetValue(0) - out_min) < 1e-6, "field data AchievedMinimumAngle = recomputed min")
if reached:
    check(out_min >= 30.0 - 1e-9, "reached: every angle >= 30 (%.4f)" % out_min)
check(reached == 1, "30 degrees reached on the UV sphere")
if ae is not None:
    emax = max(ae.GetValue(i) for i in range(ae.GetNumberOfTuples()))
    check(emax <= bound * (1 + 1e-9), "certified errors within the bound (%.6g <= %.6g)" % (emax, bound))

Delete(remesh)
Delete(src)
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
