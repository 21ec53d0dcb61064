"""Python test of vtkErrorBoundedRemesh (package errorboundedremesh), build tree or install tree.

Run with /usr/bin/python3 and PYTHONPATH set to the site-packages folder that holds
errorboundedremesh/. Optional argument: the folder the package must come from (checks that the
test really exercises that tree and not another copy on the path).

Input: a UV sphere whose pole triangles have angles near 11 degrees (ThetaResolution 32, PhiResolution 8).
Checks: the class imports, its docstring is the header's class doc (help()),
the output has the MinimumAngle / ApproximationError cell arrays, every angle recomputed
from the output points is >= the target when GetReachedMinimumAngle() says so, the certified errors
are within the absolute bound, and the input is unchanged.
"""
import io
import math
import os
import sys
import contextlib

failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL:", msg)
    else:
        print("ok:  ", msg)


import errorboundedremesh
from errorboundedremesh import vtkErrorBoundedRemesh
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkCommonDataModel import vtkPolyData

print("errorboundedremesh from", os.path.dirname(errorboundedremesh.__file__))
if len(sys.argv) > 1:
    expected = os.path.realpath(sys.argv[1])
    got = os.path.realpath(os.path.dirname(os.path.dirname(errorboundedremesh.__file__)))
    check(got == expected, "package comes from %s (got %s)" % (expected, got))

# help() shows the class documentation taken from the header
buf = io.StringIO()
with contextlib.redirect_stdout(buf):
    help(vtkErrorBoundedRemesh)
text = buf.getvalue()
check("vtkErrorBoundedRemesh" in text and "Hausdorff" in text and "minimum" in text.lower(),
      "help(vtkErrorBoundedRemesh) shows the class doc")
check("SetMinimumAngle" in text and "GetReachedMinimumAngle" in text, "help() lists the methods")

f = vtkErrorBoundedRemesh()
check(f.IsA("vtkPolyDataAlgorithm"), "is a vtkPolyDataAlgorithm")
# Defaults and ranges are checked against the header by TestPropertiesMatchHeader.py; here the
# parameters are set explicitly.
f.SetMinimumAngle(30.0)
f.SetHausdorffDistanceModeToRelative()
f.SetMaximumHausdorffDistance(0.002)

src = vtkSphereSource()
src.SetThetaResolution(32)
src.SetPhiResolution(8)
src.SetRadius(1.0)
src.Update()
inp = vtkPolyData()
inp.DeepCopy(src.GetOutput())
n_in_pts, n_in_cells = inp.GetNumberOfPoints(), inp.GetNumberOfCells()


def cell_angles(pd, c):
    ids = pd.GetCell(c).GetPointIds()
    p = [pd.GetPoint(ids.GetId(i)) for i in range(ids.GetNumberOfIds())]
    out = []
    for i in range(3):
        a, b, d = p[i], p[(i + 1) % 3], p[(i + 2) % 3]
        u = [b[k] - a[k] for k in range(3)]
        v = [d[k] - a[k] for k in range(3)]
        nu = math.sqrt(sum(x * x for x in u))
        nv = math.sqrt(sum(x * x for x in v))
        cosang = sum(u[k] * v[k] for k in range(3)) / (nu * nv)
        out.append(math.degrees(math.acos(max(-1.0, min(1.0, cosang)))))
    return out


in_min = min(min(cell_angles(inp, c)) for c in range(inp.GetNumberOfCells()))
check(in_min < 15.0, "input has bad triangles (min angle %.2f < 15)" % in_min)

f.SetInputData(inp)
f.Update()
out = f.GetOutput()
check(out.GetNumberOfCells() > 0, "output has cells (%d)" % out.GetNumberOfCells())
check(inp.GetNumberOfPoints() == n_in_pts and inp.GetNumberOfCells() == n_in_cells,
      "input unchanged")
cd = out.GetCellData()
ma = cd.GetArray("MinimumAngle")
ae = cd.GetArray("ApproximationError")
check(ma is not None, "MinimumAngle cell array present")
check(ae is not None, "ApproximationError cell array present")
check(vtkErrorBoundedRemesh.MinimumAngleArrayName() == "MinimumAngle", "array name constant")

all_tri = all(out.GetCell(c).GetNumberOfPoints() == 3 for c in range(out.GetNumberOfCells()))
check(all_tri, "output is all triangles")
angles = [cell_angles(out, c) for c in range(out.GetNumberOfCells())]
out_min = min(min(a) for a in angles)
bound = f.GetAbsoluteErrorBound()
diag = math.sqrt(sum((inp.GetBounds()[2 * i + 1] - inp.GetBounds()[2 * i]) ** 2 for i in range(3)))
check(abs(bound - 0.002 * diag) <= 1e-12 * diag, "absolute bound = 0.002 x diagonal (%.6g)" % bound)
print("reached=%s achieved min angle=%.4f (recomputed %.4f) max error=%.6g bound=%.6g" % (
    f.GetReachedMinimumAngle(), f.GetAchievedMinimumAngle(), out_min, f.GetAchievedMaximumError(), bound))
if ma is not None:
    arr_min = min(ma.GetValue(i) for i in range(ma.GetNumberOfTuples()))
    check(abs(arr_min - out_min) < 1e-6, "MinimumAngle array agrees with the geometry")
if f.GetReachedMinimumAngle():
    check(out_min >= 30.0 - 1e-9, "reached: every angle >= 30 (min %.4f)" % out_min)
else:
    check(out_min > in_min, "not reached: still improved the minimum angle")
# On this sphere the target is reachable; if this ever fails, the algorithm regressed.
check(f.GetReachedMinimumAngle(), "30 degrees reached on the UV sphere")
if ae is not None:
    emax = max(ae.GetValue(i) for i in range(ae.GetNumberOfTuples()))
    check(emax <= bound * (1 + 1e-12), "every certified cell error <= bound (%.6g <= %.6g)" % (emax, bound))
fd = out.GetFieldData()
check(fd.GetArray("AchievedMinimumAngle") is not None, "field data AchievedMinimumAngle present")

# independent one-sided check: every output vertex is within the bound of the input surface
from vtkmodules.vtkCommonDataModel import vtkStaticCellLocator, vtkGenericCell
from vtkmodules.vtkCommonCore import reference
loc = vtkStaticCellLocator()
loc.SetDataSet(inp)
loc.BuildLocator()
worst = 0.0
cp = [0.0, 0.0, 0.0]
cell = vtkGenericCell()
cid, sub, d2 = reference(0), reference(0), reference(0.0)
for i in range(out.GetNumberOfPoints()):
    loc.FindClosestPoint(out.GetPoint(i), cp, cell, cid, sub, d2)
    worst = max(worst, math.sqrt(float(d2)))
check(worst <= bound * (1 + 1e-9), "output vertices within the bound of the input (%.6g)" % worst)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
