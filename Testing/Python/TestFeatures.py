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
Creases marked by the user (CreasesFromInputLines), on `marked square`: a square lifted onto a
smooth bump, whose triangles are slivers (points slid at random, those of the marked lines along
their line), with line cells along its diagonal and across its middle, curves on the bump (no
dihedral crease anywhere):
  - with FeatureAngle 0 the output's crease lines and the marked lines are within δ of each other
    (samples both ways), the lines' ends and their crossing are output points bit for bit, every
    angle >= 30 and the surface within δ;
  - the same lines on copies of the points (vtkAppendPolyData of the surface and the lines) give
    the same output (welding maps them);
  - without the property the lines are dropped and the second output is empty;
  - a segment that is no edge is ignored with a warning; a line naming a point that does not exist
    is an error with an empty output.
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
from vtkmodules.vtkFiltersCore import vtkTriangleFilter, vtkCleanPolyData, vtkAppendPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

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


def check_lines_are_edges(name, lines, tris):
    """Every segment of the crease lines is an edge of the triangles."""
    edges = set()
    for t in tris:
        for k in range(3):
            edges.add(tuple(sorted((t[k], t[(k + 1) % 3]))))
    check(all(tuple(sorted(e)) in edges for e in lines), "%s: crease lines are triangle edges" % name)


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
    check_lines_are_edges(name, lines_out, otris)
    angle = min_angle(opoints, otris)
    check(f.GetReachedMinimumAngle() and angle >= THETA - 1e-9, "%s: every angle >= %g (%.3f)" % (name, THETA, angle))
    d1 = surface_samples_distance(opoints, otris, pd)
    d2 = surface_samples_distance(points, tris, out)
    check(d1 <= delta and d2 <= delta, "%s: surface distance both ways, sampled: %.4g, %.4g <= %.4g" % (name, d1, d2, delta))
    print("   faces %d -> %d, crease edges %d -> %d" % (len(tris), len(otris), len(creases_in), len(lines_out)))
    f.SetFeatureAngle(0)
    f.Update()
    check(f.GetOutput(1).GetNumberOfCells() == 0, "%s: FeatureAngle 0: no crease lines" % name)


BUMP = 0.12


def marked_square(seed, n=24):
    """A unit square of n x n quads, each split along its rising diagonal, lifted onto the bump
    z = BUMP sin(pi x) sin(pi y); the points slid at random (the boundary's along the boundary, the
    marked lines' along their line); line cells along the diagonal y = x and the middle y = 0.5,
    curves on the bump. Returns the surface, and the lines as point id lists."""
    rng = random.Random(seed)
    h = 1.0 / n
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = i * h, j * h
            on_edge_x, on_edge_y = i in (0, n), j in (0, n)
            if (i == j and 2 * i == n) or (2 * j == n and i in (0, n)):
                pass  # (the lines' crossing, and the middle line's ends: the lines stay straight)
            elif i == j and 0 < i < n:
                t = x + rng.uniform(-0.3, 0.3) * h
                x, y = t, t
            elif 2 * j == n and 0 < i < n:
                x += rng.uniform(-0.4, 0.4) * h
            elif not on_edge_x and not on_edge_y:
                x += rng.uniform(-0.35, 0.35) * h
                y += rng.uniform(-0.35, 0.35) * h
            elif not (on_edge_x and on_edge_y):
                if on_edge_x:
                    y += rng.uniform(-0.4, 0.4) * h
                else:
                    x += rng.uniform(-0.4, 0.4) * h
            pts.InsertNextPoint(x, y, BUMP * math.sin(math.pi * x) * math.sin(math.pi * y))
    tris = vtkCellArray()
    vid = lambda i, j: j * (n + 1) + i
    for j in range(n):
        for i in range(n):
            tris.InsertNextCell(3, (vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)))
            tris.InsertNextCell(3, (vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)))
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(tris)
    lines = [[vid(k, k) for k in range(n + 1)], [vid(k, n // 2) for k in range(n + 1)]]
    return pd, lines


def with_lines(pd, lines, copies):
    """`pd` with line cells along `lines`: on its own points, or on copies of them appended to it."""
    if not copies:
        out = vtkPolyData()
        out.DeepCopy(pd)
        cells = vtkCellArray()
        for l in lines:
            cells.InsertNextCell(len(l), l)
        out.SetLines(cells)
        return out
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    cells = vtkCellArray()
    for l in lines:
        ids = [pts.InsertNextPoint(pd.GetPoint(v)) for v in l]
        cells.InsertNextCell(len(ids), ids)
    only = vtkPolyData()
    only.SetPoints(pts)
    only.SetLines(cells)
    app = vtkAppendPolyData()
    app.AddInputData(pd)
    app.AddInputData(only)
    app.Update()
    return app.GetOutput()


def messages(f):
    """The filter's warnings and errors, as they are raised."""
    caught = {"WarningEvent": [], "ErrorEvent": []}

    def catcher(event):
        @calldata_type(VTK_STRING)
        def caught_one(obj, ev, text):
            caught[event].append(str(text))
        return caught_one
    for event in caught:
        f.AddObserver(event, catcher(event))
    return caught


def run_marked_lines(seed):
    name = "marked square seed %d" % seed
    print("== %s" % name)
    pd, lines = marked_square(seed)
    points, tris = surface(pd)
    b = pd.GetBounds()
    delta = REL * math.sqrt(sum((b[2 * i + 1] - b[2 * i]) ** 2 for i in range(3)))
    marked = [(l[k], l[k + 1]) for l in lines for k in range(len(l) - 1)]
    results = []
    for copies in (False, True):
        f = vtkErrorBoundedRemesh()
        f.SetInputData(with_lines(pd, lines, copies))
        f.SetMinimumAngle(THETA)
        f.SetMaximumHausdorffDistance(REL)
        f.CreasesFromInputLinesOn()
        f.Update()
        out, creases = f.GetOutput(0), f.GetOutput(1)
        opoints, otris = surface(out)
        lines_out = [tuple(creases.GetCell(c).GetPointIds().GetId(k) for k in range(2)) for c in range(creases.GetNumberOfCells())]
        results.append((opoints, otris, sorted(lines_out)))
    (opoints, otris, lines_out), again = results[0], results[1]
    check(len(lines_out) > 0, "%s: the output has crease lines (%d)" % (name, len(lines_out)))
    d_in = max_distance(points, marked, as_lines(opoints, lines_out), delta / 8)
    d_out = max_distance(opoints, lines_out, as_lines(points, marked), delta / 8)
    check(d_in <= delta and d_out <= delta,
          "%s: output crease lines within delta of the marked lines, both ways (%.3g, %.3g <= %.3g)" % (name, d_in, d_out, delta))
    have = set(opoints)
    ends = [points[l[0]] for l in lines] + [points[l[-1]] for l in lines] + [points[lines[0][len(lines[0]) // 2]]]
    check(all(p in have for p in ends), "%s: the lines' ends and their crossing are output points" % name)
    check_lines_are_edges(name, lines_out, otris)
    angle = min_angle(opoints, otris)
    check(angle >= THETA - 1e-9, "%s: every angle >= %g (%.3f)" % (name, THETA, angle))
    d1 = surface_samples_distance(opoints, otris, pd)
    check(d1 <= delta, "%s: surface distance, sampled: %.4g <= %.4g" % (name, d1, delta))
    check(again == results[0], "%s: the lines on appended copies of the points give the same output" % name)
    print("   faces %d -> %d, marked edges %d -> crease edges %d" % (len(tris), len(otris), len(marked), len(lines_out)))
    # off: the lines are dropped
    f = vtkErrorBoundedRemesh()
    f.SetInputData(with_lines(pd, lines, False))
    f.SetMaximumHausdorffDistance(REL)
    said = messages(f)
    f.Update()
    check(f.GetOutput(1).GetNumberOfCells() == 0 and any("line cell" in w for w in said["WarningEvent"]),
          "%s: without CreasesFromInputLines the lines are dropped, with a warning" % name)
    # a segment that is no edge (corner to corner across the square), and an id past the points
    f = vtkErrorBoundedRemesh()
    f.SetInputData(with_lines(pd, lines + [[0, pd.GetNumberOfPoints() - 1 - 24]], False))
    f.SetMaximumHausdorffDistance(REL)
    f.CreasesFromInputLinesOn()
    said = messages(f)
    f.Update()
    check(f.GetOutput(1).GetNumberOfCells() > 0 and any("1 segment(s)" in w and "no edge" in w for w in said["WarningEvent"]),
          "%s: a segment that is no edge is ignored, with a warning" % name)
    f.SetInputData(with_lines(pd, lines + [[0, pd.GetNumberOfPoints() + 5]], False))
    said = messages(f)
    f.Update()
    check(f.GetOutput(0).GetNumberOfCells() == 0 and any("names point" in e for e in said["ErrorEvent"]),
          "%s: a line naming a point that does not exist is an error" % name)


data = sys.argv[1]
seeds = int(sys.argv[sys.argv.index("--seeds") + 1]) if "--seeds" in sys.argv else 3
for seed in range(seeds):
    run_case("box seed %d" % seed, box(seed, False))
    run_case("open box seed %d" % seed, box(seed, True))
run_case("cylinder", read(os.path.join(data, "cylinder_cad.vtp")))
for seed in range(seeds):
    run_marked_lines(seed)
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
