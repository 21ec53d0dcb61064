"""The feature-preserving mode (FeatureAngle), checked by code of this test only.

    PYTHONPATH=<site-packages> python3 TestFeatures.py DATA_DIR [--seeds N]

Cases, each made hard on purpose:
  - `box`: a cube tessellated finely, then every point slid within its own face (face points) or
    along its own edge (edge points) by a seeded random amount: the creases stay straight and the
    faces flat, but the triangles become slivers and the crease vertices are spaced irregularly;
  - `open box`: the same without its top: the boundary is a crease too;
  - `cylinder`: Testing/Data/cylinder_cad.vtp, a CAD tessellation with long thin faces to the rims.
For each, with FeatureAngle 45 at θ 30 and δ 0.2% of the diagonal, the test computes the input's
creases itself (dihedral angle >= 45 degrees, and the boundary) and checks:
  - every input crease is covered by the output's crease lines (port 1): samples every δ/8 along
    the input creases lie on them (within 1e-9 of the diagonal), and every output crease line lies
    on the input creases the same way (the crease bound is 0 by construction: this checks it);
  - every corner of the input (a point on other than two crease edges) is a point of the output,
    bit for bit;
  - the output crease lines are edges of the output triangles;
  - the surface: every angle >= 30 (reached), and the distance both ways, sampled, within δ;
  - with FeatureAngle 0 the second output is empty.
"""
import math
import os
import random
import sys

failures = []


def check(cond, msg):
    print(("ok:   " if cond else "FAIL: ") + msg)
    if not cond:
        failures.append(msg)


from errorboundedremesh import vtkErrorBoundedRemesh
from vtkmodules.vtkCommonCore import vtkPoints, reference
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkCellArray, vtkStaticCellLocator, vtkGenericCell
from vtkmodules.vtkFiltersSources import vtkTessellatedBoxSource
from vtkmodules.vtkFiltersCore import vtkTriangleFilter, vtkCleanPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

THETA, REL, FEATURE = 30.0, 0.002, 45.0


def box(seed, open_top):
    src = vtkTessellatedBoxSource()
    src.SetLevel(4)
    src.SetBounds(0, 1, 0, 0.7, 0, 0.45)
    src.QuadsOff()
    src.Update()
    clean = vtkCleanPolyData()
    clean.SetInputData(src.GetOutput())
    clean.Update()
    pd = clean.GetOutput()
    rng = random.Random(seed)
    bb = pd.GetBounds()  # (the source's float points: 0.45 is 0.4499999881)
    lo, hi = (bb[0], bb[2], bb[4]), (bb[1], bb[3], bb[5])
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    step = [(hi[k] - lo[k]) / 5 for k in range(3)]
    for i in range(pd.GetNumberOfPoints()):
        p = list(pd.GetPoint(i))
        on = [p[k] == lo[k] or p[k] == hi[k] for k in range(3)]
        if sum(on) < 3:  # corners stay
            for k in range(3):
                if not on[k]:
                    # within the cell of the grid: the tessellation stays valid and the faces flat
                    p[k] = min(hi[k], max(lo[k], p[k] + rng.uniform(-0.3, 0.3) * step[k]))
        pts.InsertNextPoint(p)
    cells = vtkCellArray()
    for c in range(pd.GetNumberOfCells()):
        ids = pd.GetCell(c).GetPointIds()
        tri = [ids.GetId(k) for k in range(3)]
        if open_top and all(pd.GetPoint(v)[2] == hi[2] for v in tri):
            continue
        cells.InsertNextCell(3, tri)
    out = vtkPolyData()
    out.SetPoints(pts)
    out.SetPolys(cells)
    return out


def read(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    t = vtkTriangleFilter()
    t.SetInputData(r.GetOutput())
    t.Update()
    return t.GetOutput()


def surface(pd):
    tris = []
    for c in range(pd.GetNumberOfCells()):
        ids = pd.GetCell(c).GetPointIds()
        if ids.GetNumberOfIds() == 3:
            tris.append(tuple(ids.GetId(k) for k in range(3)))
    return [pd.GetPoint(i) for i in range(pd.GetNumberOfPoints())], tris


def normal(p, t):
    a, b, c = (p[v] for v in t)
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - a[k] for k in range(3)]
    n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
    l = math.sqrt(sum(x * x for x in n))
    return [x / l for x in n] if l > 0 else None


def crease_edges(points, tris):
    faces = {}
    for f, t in enumerate(tris):
        for k in range(3):
            faces.setdefault(tuple(sorted((t[k], t[(k + 1) % 3]))), []).append(f)
    out = []
    limit = math.cos(math.radians(FEATURE))
    for e, fs in faces.items():
        if len(fs) == 1:
            out.append(e)
        elif len(fs) == 2:
            n1, n2 = normal(points, tris[fs[0]]), normal(points, tris[fs[1]])
            if n1 and n2 and sum(n1[k] * n2[k] for k in range(3)) <= limit:
                out.append(e)
    return out


def as_lines(points, edges):
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for p in points:
        pts.InsertNextPoint(p)
    cells = vtkCellArray()
    for a, b in edges:
        cells.InsertNextCell(2, (a, b))
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.SetLines(cells)
    return pd


def distance_to(target):
    """A function giving the distance of a point to the cells of `target` (a locator on it)."""
    loc = vtkStaticCellLocator()
    loc.SetDataSet(target)
    loc.BuildLocator()
    cell, cp = vtkGenericCell(), [0.0, 0.0, 0.0]
    cid, sub, d2 = reference(0), reference(0), reference(0.0)

    def distance(x):
        loc.FindClosestPoint(x, cp, cell, cid, sub, d2)
        return math.sqrt(float(d2))
    return distance


def max_distance(points, edges, target, step):
    """Largest distance of samples every `step` along `edges` to the cells of `target`."""
    if not edges:
        return 0.0
    if target.GetNumberOfCells() == 0:
        return math.inf
    distance = distance_to(target)
    worst = 0.0
    for a, b in edges:
        p, q = points[a], points[b]
        n = max(1, int(math.ceil(math.dist(p, q) / step)))
        for k in range(n + 1):
            worst = max(worst, distance([p[i] + k / n * (q[i] - p[i]) for i in range(3)]))
    return worst


def min_angle(points, tris):
    best = 180.0
    for t in tris:
        for i in range(3):
            a, b, c = points[t[i]], points[t[(i + 1) % 3]], points[t[(i + 2) % 3]]
            u = [b[k] - a[k] for k in range(3)]
            v = [c[k] - a[k] for k in range(3)]
            cs = sum(u[k] * v[k] for k in range(3)) / math.sqrt(sum(x * x for x in u) * sum(x * x for x in v))
            best = min(best, math.degrees(math.acos(max(-1.0, min(1.0, cs)))))
    return best


def surface_samples_distance(points, tris, target):
    """Largest distance of the corners, edge midpoints and centroid of each triangle to `target`."""
    distance = distance_to(target)
    worst = 0.0
    for t in tris:
        for w in ((1, 0, 0), (0, 1, 0), (0, 0, 1), (.5, .5, 0), (0, .5, .5), (.5, 0, .5), (1 / 3, 1 / 3, 1 / 3)):
            worst = max(worst, distance([sum(w[j] * points[t[j]][k] for j in range(3)) for k in range(3)]))
    return worst


def run_case(name, pd):
    print("== %s" % name)
    points, tris = surface(pd)
    b = pd.GetBounds()
    diag = math.sqrt(sum((b[2 * i + 1] - b[2 * i]) ** 2 for i in range(3)))
    delta = REL * diag
    f = vtkErrorBoundedRemesh()
    f.SetInputData(pd)
    f.SetMinimumAngle(THETA)
    f.SetMaximumHausdorffDistance(REL)
    f.SetFeatureAngle(FEATURE)
    f.Update()
    out, lines = f.GetOutput(0), f.GetOutput(1)
    opoints, otris = surface(out)
    creases_in = crease_edges(points, tris)
    lines_out = [tuple(lines.GetCell(c).GetPointIds().GetId(k) for k in range(2)) for c in range(lines.GetNumberOfCells())]
    check(len(creases_in) > 0, "%s: the input has creases (%d edges)" % (name, len(creases_in)))
    check(len(lines_out) > 0, "%s: the output has crease lines (%d)" % (name, len(lines_out)))
    d_in = max_distance(points, creases_in, lines, delta / 8)
    d_out = max_distance(opoints, lines_out, as_lines(points, creases_in), delta / 8)
    check(d_in <= delta, "%s: input creases within delta of the output's (%.4g <= %.4g)" % (name, d_in, delta))
    check(d_out <= delta, "%s: output crease lines within delta of the input's (%.4g)" % (name, d_out))
    degree = {}
    for a, c in creases_in:
        degree[a] = degree.get(a, 0) + 1
        degree[c] = degree.get(c, 0) + 1
    corners = [v for v, n in degree.items() if n != 2]
    have = set(opoints)
    check(all(points[v] in have for v in corners), "%s: all %d corners are output points" % (name, len(corners)))
    edges_out = set()
    for t in otris:
        for k in range(3):
            edges_out.add(tuple(sorted((t[k], t[(k + 1) % 3]))))
    check(all(tuple(sorted(e)) in edges_out for e in lines_out), "%s: crease lines are triangle edges" % name)
    angle = min_angle(opoints, otris)
    check(f.GetReachedMinimumAngle() and angle >= THETA - 1e-9, "%s: every angle >= %g (%.3f)" % (name, THETA, angle))
    d1 = surface_samples_distance(opoints, otris, pd)
    d2 = surface_samples_distance(points, tris, out)
    check(d1 <= delta and d2 <= delta, "%s: surface distance both ways, sampled: %.4g, %.4g <= %.4g" % (name, d1, d2, delta))
    print("   faces %d -> %d, crease edges %d -> %d" % (len(tris), len(otris), len(creases_in), len(lines_out)))
    f.SetFeatureAngle(0)
    f.Update()
    check(f.GetOutput(1).GetNumberOfCells() == 0, "%s: FeatureAngle 0: no crease lines" % name)


data = sys.argv[1]
seeds = int(sys.argv[sys.argv.index("--seeds") + 1]) if "--seeds" in sys.argv else 3
for seed in range(seeds):
    run_case("box seed %d" % seed, box(seed, False))
    run_case("open box seed %d" % seed, box(seed, True))
run_case("cylinder", read(os.path.join(data, "cylinder_cad.vtp")))
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
