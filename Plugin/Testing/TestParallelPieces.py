"""pvbatch test under MPI: Error-Bounded Remesh on a surface split into pieces across the ranks.

    mpiexec -n N pvbatch TestParallelPieces.py PLUGIN.so CASE [--ranks N] [--ghosts]
    pvpython TestParallelPieces.py PLUGIN.so CASE --connect PORT [--ranks N]   (a pvserver on N ranks)

CASE is `closed` (Testing/Data/spot.ply), `open` (Testing/Data/hemisphere.vtp), `components`
(genus2.vtp, sphere_uv.vtp and hemisphere.vtp side by side: three components, one open) or
`source` (ParaView's Sphere source, which makes each rank's piece itself: its seam points are
computed on each side and differ in the last bits). Except for `source`, the pipeline is what a
ParaView user builds on a parallel server:
    reader -> RedistributeDataSet -> ExtractSurface -> ErrorBoundedRemesh
so every rank holds a piece of the surface; with --ghosts a GhostCellsGenerator adds two layers of
ghost cells to each piece. The output of all ranks is fetched and checked against
the whole input, read again on its own, with code of this script only (no array or count of the
filter is trusted):
  - the pieces really were spread (with N > 1 more than one rank had input cells);
  - after welding points with identical coordinates the output has boundary edges only where the
    input has (none for a closed surface: no crack along the piece seams), the input's boundary
    loops, components and Euler characteristic, no non-manifold edge, and no triangle twice;
  - every angle recomputed from the points is at least the target;
  - the distance both ways, sampled densely (corners, edge points and interior points of every
    triangle), is within the bound, which is relative to the bounding box of the whole input;
  - AbsoluteErrorBound is that bound on every rank's proxy (the ranks agree).
"""
import math
import os
import sys
import tempfile

from paraview import servermanager
from paraview.simple import (LoadPlugin, OpenDataFile, RedistributeDataSet, ExtractSurface, Delete)
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkStaticCellLocator, vtkGenericCell
from vtkmodules.vtkCommonCore import vtkMath, reference
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkCommonTransforms import vtkTransform

THETA = 30.0
SPHERE = (32, 8)  # the `source` case's resolutions (pole triangles near 11 degrees)
RELATIVE_BOUND = 0.002

failures = []


def check(cond, msg):
    print(("ok:   " if cond else "FAIL: ") + msg)
    sys.stdout.flush()
    if not cond:
        failures.append(msg)


here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(here, "..", "..", "Testing", "Data")


def read(path):
    r = vtkPLYReader() if path.endswith(".ply") else vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def whole_input(case, workdir):
    """The case's surface as one file (its path) and as polydata."""
    if case == "closed":
        path = os.path.join(data, "spot.ply")
        return path, read(path)
    if case == "open":
        path = os.path.join(data, "hemisphere.vtp")
        return path, read(path)
    if case == "components":
        append = vtkAppendPolyData()
        offset = 0.0
        for name in ("genus2.vtp", "sphere_uv.vtp", "hemisphere.vtp"):
            pd = read(os.path.join(data, name))
            b = pd.GetBounds()
            t = vtkTransform()
            t.Translate(offset - b[0], 0.0, 0.0)
            offset += (b[1] - b[0]) * 1.25
            tf = vtkTransformPolyDataFilter()
            tf.SetTransform(t)
            tf.SetInputData(pd)
            tf.Update()
            append.AddInputData(tf.GetOutput())
        append.Update()
        path = os.path.join(workdir, "components.vtp")
        w = vtkXMLPolyDataWriter()
        w.SetFileName(path)
        w.SetInputData(append.GetOutput())
        w.SetDataModeToBinary()
        w.Write()
        return path, read(path)
    if case == "source":
        from vtkmodules.vtkFiltersSources import vtkSphereSource
        sphere = vtkSphereSource()
        sphere.SetThetaResolution(SPHERE[0])
        sphere.SetPhiResolution(SPHERE[1])
        sphere.Update()
        return None, sphere.GetOutput()
    raise SystemExit("unknown case " + case)


def triangles(pd):
    """Points (welded by identical coordinates) and triangles of pd, as Python lists."""
    index = {}
    points = []
    remap = []
    for i in range(pd.GetNumberOfPoints()):
        p = pd.GetPoint(i)
        if p not in index:
            index[p] = len(points)
            points.append(p)
        remap.append(index[p])
    tris = []
    ok = True
    for c in range(pd.GetNumberOfCells()):
        ids = pd.GetCell(c).GetPointIds()
        if ids.GetNumberOfIds() != 3:
            ok = False
            continue
        tris.append(tuple(remap[ids.GetId(k)] for k in range(3)))
    return points, tris, ok


def topology(points, tris):
    edges = {}
    for t in tris:
        for k in range(3):
            e = tuple(sorted((t[k], t[(k + 1) % 3])))
            edges[e] = edges.get(e, 0) + 1
    parent = list(range(len(tris)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    first = {}
    for f, t in enumerate(tris):
        for k in range(3):
            e = tuple(sorted((t[k], t[(k + 1) % 3])))
            if e in first:
                a, b = find(f), find(first[e])
                if a != b:
                    parent[a] = b
            else:
                first[e] = f
    used = set(v for t in tris for v in t)
    # boundary loops: components of the graph of the boundary edges
    loop_of = {}

    def root(v):
        while loop_of[v] != v:
            loop_of[v] = loop_of[loop_of[v]]
            v = loop_of[v]
        return v

    for (a, b), n in edges.items():
        if n == 1:
            loop_of.setdefault(a, a)
            loop_of.setdefault(b, b)
            ra, rb = root(a), root(b)
            if ra != rb:
                loop_of[ra] = rb
    boundary_edges = sum(1 for n in edges.values() if n == 1)
    return {
        # (an open surface's boundary edges are not a topological invariant, its loops are; a
        # closed one has none, so a crack along a seam shows here)
        "boundary edges == 0": int(boundary_edges == 0),
        "boundary loops": len(set(root(v) for v in loop_of)),
        "non-manifold edges": sum(1 for n in edges.values() if n > 2),
        "components": len(set(find(f) for f in range(len(tris)))),
        "Euler characteristic": len(used) - len(edges) + len(tris),
        "repeated triangles": len(tris) - len(set(tuple(sorted(t)) for t in tris)),
    }


def min_angle(points, tris):
    best = 180.0
    for t in tris:
        p = [points[v] for v in t]
        for i in range(3):
            a, b, d = p[i], p[(i + 1) % 3], p[(i + 2) % 3]
            u = [b[k] - a[k] for k in range(3)]
            v = [d[k] - a[k] for k in range(3)]
            nu, nv = math.sqrt(sum(x * x for x in u)), math.sqrt(sum(x * x for x in v))
            if nu == 0 or nv == 0:
                return 0.0
            cs = sum(u[k] * v[k] for k in range(3)) / (nu * nv)
            best = min(best, math.degrees(math.acos(max(-1.0, min(1.0, cs)))))
    return best


SAMPLES = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (0.5, 0.5, 0), (0, 0.5, 0.5), (0.5, 0, 0.5),
           (1 / 3, 1 / 3, 1 / 3), (0.75, 0.125, 0.125), (0.125, 0.75, 0.125), (0.125, 0.125, 0.75),
           (0.25, 0.75, 0), (0.75, 0.25, 0), (0, 0.25, 0.75), (0, 0.75, 0.25), (0.25, 0, 0.75),
           (0.75, 0, 0.25)]


def max_sampled_distance(points, tris, target):
    """Largest distance from the samples of (points, tris) to the surface `target`."""
    loc = vtkStaticCellLocator()
    loc.SetDataSet(target)
    loc.BuildLocator()
    cell = vtkGenericCell()
    closest = [0.0, 0.0, 0.0]
    cid, sub, d2 = reference(0), reference(0), reference(0.0)
    worst = 0.0
    for t in tris:
        p = [points[v] for v in t]
        for w in SAMPLES:
            x = [w[0] * p[0][k] + w[1] * p[1][k] + w[2] * p[2][k] for k in range(3)]
            loc.FindClosestPoint(x, closest, cell, cid, sub, d2)
            worst = max(worst, math.sqrt(float(d2)))
    return worst


args = sys.argv[1:]
plugin, case = args[0], args[1]
expected_ranks = int(args[args.index("--ranks") + 1]) if "--ranks" in args else None
if "--connect" in args:
    # pvpython as the client of a pvserver running on MPI ranks (run-pvserver-test.sh)
    from paraview.simple import Connect
    Connect("localhost", int(args[args.index("--connect") + 1]))
    LoadPlugin(plugin, remote=True, ns=globals())
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
else:
    LoadPlugin(plugin, remote=False, ns=globals())
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
print("case %s on %d rank(s)" % (case, ranks))
if expected_ranks is not None:
    check(ranks == expected_ranks, "running on %d ranks (%d)" % (expected_ranks, ranks))

workdir = tempfile.mkdtemp(prefix="ebr-parallel-")
path, whole = whole_input(case, workdir)
if path is None:
    from paraview.simple import Sphere, PassArrays
    reader = Sphere(ThetaResolution=SPHERE[0], PhiResolution=SPHERE[1])
    pieces = PassArrays(Input=reader)  # (a stage to keep the shape of the pipeline)
    surface = ExtractSurface(Input=pieces)
else:
    reader = OpenDataFile(path)
    pieces = RedistributeDataSet(Input=reader)
    surface = ExtractSurface(Input=pieces)
upstream = surface
if "--ghosts" in args:
    # a ghost layer on every piece: the filter must not remesh those cells twice
    from paraview.simple import GhostCellsGenerator
    upstream = GhostCellsGenerator(Input=surface)
    upstream.BuildIfRequired = 0
    upstream.MinimumNumberOfGhosts = 2
    ghosts = servermanager.Fetch(upstream, 1) if ranks > 1 else servermanager.Fetch(upstream)
    ghost_array = ghosts.GetCellData().GetArray("vtkGhostType") if ghosts else None
    check(ghost_array is not None and ghost_array.GetRange()[1] > 0, "the pieces have ghost cells")
remesh = ErrorBoundedRemesh(Input=upstream)  # noqa: F821 (defined by LoadPlugin)
remesh.MinimumAngle = THETA
remesh.MaximumHausdorffDistance = RELATIVE_BOUND
remesh.HausdorffDistanceMode = "Relative to bounding-box diagonal"
remesh.UpdatePipeline()
remesh.UpdatePropertyInformation()

# the pieces were spread: count the input cells of each rank
surface.UpdatePipeline()
cells_per_rank = []
for r in range(ranks):
    piece = servermanager.Fetch(surface, r) if ranks > 1 else servermanager.Fetch(surface)
    cells_per_rank.append(piece.GetNumberOfCells() if piece else 0)
print("input cells per rank:", cells_per_rank)
if ranks > 1:
    check(sum(1 for n in cells_per_rank if n > 0) > 1, "the input is spread over more than one rank")

out = servermanager.Fetch(remesh)
check(out is not None and out.GetNumberOfCells() > 0, "fetched output has cells")
in_points, in_tris, _ = triangles(whole)
out_points, out_tris, all_tris = triangles(out)
check(all_tris, "output cells are triangles")
tin, tout = topology(in_points, in_tris), topology(out_points, out_tris)
for key in tin:
    want = 0 if key in ("repeated triangles", "non-manifold edges") else tin[key]
    check(tout[key] == want, "%s: %d (input %d)" % (key, tout[key], tin[key]))

b = whole.GetBounds()
diag = math.sqrt(sum((b[2 * i + 1] - b[2 * i]) ** 2 for i in range(3)))
bound = RELATIVE_BOUND * diag
reported = remesh.GetPropertyValue("AbsoluteErrorBound")
check(abs(reported - bound) <= 1e-9 * diag,
      "AbsoluteErrorBound %.6g = %.4g x the whole input's diagonal (%.6g)" % (reported, RELATIVE_BOUND, bound))
reached = int(remesh.GetPropertyValue("ReachedMinimumAngle"))
angle = min_angle(out_points, out_tris)
check(reached == 1 and angle >= THETA - 1e-9, "every angle >= %g (%.4f, reached %d)" % (THETA, angle, reached))

out_pd = out
whole_pd = whole
d_out = max_sampled_distance(out_points, out_tris, whole_pd)
d_in = max_sampled_distance(in_points, in_tris, out_pd)
check(d_out <= bound, "output to input, sampled: %.6g <= %.6g" % (d_out, bound))
check(d_in <= bound, "input to output, sampled: %.6g <= %.6g" % (d_in, bound))
print("faces in %d, out %d" % (len(in_tris), len(out_tris)))

check(out.GetCellData().GetArray("vtkGhostType") is None, "no ghost array on the output")
for p in (remesh,) + ((upstream,) if upstream is not surface else ()) + (surface, pieces, reader):
    Delete(p)
if failures:
    print("%d check(s) failed" % len(failures))
    # (no sys.exit on success: mpiexec would kill the other ranks and fail, BUILD-FACTS)
    sys.exit(1)
print("all checks passed")
