#!/usr/bin/env python3
"""CAD tessellations of the kind CSG modellers export, remeshed and checked with meshmetrics.

  Benchmarks/cad_cases.py --ebremesh build/bin/ebremesh --meshmetrics PATH [--out DIR]
                          [--seeds N] [--theta 30,35] [--keep-failures DIR]

Run with Debian's /usr/bin/python3 (VTK's Python modules). Each seed makes one part from coarse
primitives, as a CSG tool tessellates them: boxes (two triangles a side), cylinders with their caps
as fans (long slivers and needles), low-resolution spheres, extruded star and L profiles (caps
triangulated as fans), each randomly placed, scaled and rotated. They are combined the ways such
files come: a real union (vtkBooleanOperationPolyDataFilter, which leaves slivers and sometimes
crossings), parts merely appended where they overlap (crossings of their own), and parts that touch
face to face or along an edge (coplanar contacts, non-manifold edges after welding). The part is
written as a binary STL (float coordinates, a triangle soup, as exported), remeshed by ebremesh at
each theta with delta 0.2% of the diagonal, and checked by meshmetrics (certified Hausdorff bound at
--hd-error 1e-6, angles, topology, intersecting face pairs). Prints a Markdown table; with
--keep-failures, inputs whose output misses theta or adds intersecting pairs are copied there.
"""
import argparse
import json
import math
import os
import random
import shutil
import subprocess
import sys

from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkTriangleFilter, vtkCleanPolyData
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter, vtkBooleanOperationPolyDataFilter
from vtkmodules.vtkFiltersModeling import vtkLinearExtrusionFilter
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkCylinderSource, vtkSphereSource
from vtkmodules.vtkIOGeometry import vtkSTLWriter


def triangles(alg_or_pd):
    t = vtkTriangleFilter()
    if isinstance(alg_or_pd, vtkPolyData):
        t.SetInputData(alg_or_pd)
    else:
        t.SetInputConnection(alg_or_pd.GetOutputPort())
    t.Update()
    out = vtkPolyData()
    out.DeepCopy(t.GetOutput())
    return out


def placed(pd, rng, scale=1.0, spread=0.6):
    tr = vtkTransform()
    tr.Translate(*[rng.uniform(-spread, spread) for _ in range(3)])
    tr.RotateWXYZ(rng.uniform(0, 360), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1) + 1e-3)
    tr.Scale(*[scale * rng.uniform(0.5, 1.5) for _ in range(3)])
    f = vtkTransformPolyDataFilter()
    f.SetTransform(tr)
    f.SetInputData(pd)
    f.Update()
    out = vtkPolyData()
    out.DeepCopy(f.GetOutput())
    return out


def box(rng):
    c = vtkCubeSource()
    return triangles(c)


def cylinder(rng):
    c = vtkCylinderSource()
    c.SetResolution(rng.choice([8, 12, 24, 48]))
    c.SetHeight(rng.uniform(0.5, 3.0))
    c.SetRadius(rng.uniform(0.1, 0.6))
    c.CappingOn()
    return triangles(c)


def sphere(rng):
    s = vtkSphereSource()
    s.SetThetaResolution(rng.choice([6, 8, 12]))
    s.SetPhiResolution(rng.choice([4, 6, 8]))
    s.SetRadius(rng.uniform(0.3, 0.7))
    return triangles(s)


def extrusion(rng):
    # a star or an L profile, extruded, its caps one polygon each (triangulated as fans)
    pts = vtkPoints()
    if rng.random() < 0.5:
        n = rng.choice([5, 6, 8])
        r0, r1 = rng.uniform(0.15, 0.35), rng.uniform(0.5, 0.9)
        for i in range(2 * n):
            r = r1 if i % 2 == 0 else r0
            a = math.pi * i / n
            pts.InsertNextPoint(r * math.cos(a), r * math.sin(a), 0)
    else:
        w = rng.uniform(0.1, 0.3)
        for x, y in [(0, 0), (1, 0), (1, w), (w, w), (w, 1), (0, 1)]:
            pts.InsertNextPoint(x, y, 0)
    poly = vtkCellArray()
    poly.InsertNextCell(pts.GetNumberOfPoints())
    for i in range(pts.GetNumberOfPoints()):
        poly.InsertCellPoint(i)
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(poly)
    e = vtkLinearExtrusionFilter()
    e.SetInputData(pd)
    e.SetExtrusionTypeToVectorExtrusion()
    e.SetVector(0, 0, rng.uniform(0.2, 1.5))
    e.CappingOn()
    return triangles(e)


PRIMITIVES = [box, cylinder, sphere, extrusion]


def union(a, b):
    f = vtkBooleanOperationPolyDataFilter()
    f.SetOperationToUnion()
    f.SetInputData(0, a)
    f.SetInputData(1, b)
    f.Update()
    out = f.GetOutput()
    if out.GetNumberOfPolys() == 0:
        return None
    return triangles(out)


def append(parts):
    a = vtkAppendPolyData()
    for p in parts:
        a.AddInputData(p)
    a.Update()
    return triangles(a.GetOutput())


def touching_pair(rng):
    # two boxes sharing part of a face (coplanar contact), or an edge (non-manifold after welding)
    a = triangles(vtkCubeSource())
    c = vtkCubeSource()
    if rng.random() < 0.5:
        c.SetCenter(1.0, rng.choice([0.0, 0.25]), 0.0)  # face to face
    else:
        c.SetCenter(1.0, 1.0, 0.0)  # along an edge
    return append([a, triangles(c)])


def make_part(seed):
    rng = random.Random(seed)
    kind = seed % 3
    prims = [rng.choice(PRIMITIVES)(rng) for _ in range(rng.randint(2, 4))]
    prims = [placed(p, rng) for p in prims]
    if kind == 0:  # a union of the first two, the rest appended
        u = union(prims[0], prims[1])
        parts = ([u] if u is not None else prims[:2]) + prims[2:]
        how = "union" + ("" if u is not None else " (failed: appended)") + (" + appended" if len(prims) > 2 else "")
        return append(parts), how
    if kind == 1:
        return append(prims), "appended, overlapping"
    return append([touching_pair(rng)] + [placed(p, rng, spread=3.0) for p in prims[:1]]), "touching boxes + one apart"


def write_stl(pd, path):
    w = vtkSTLWriter()
    w.SetFileName(path)
    w.SetInputData(pd)
    w.SetFileTypeToBinary()
    w.Write()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ebremesh", default="build/bin/ebremesh")
    ap.add_argument("--meshmetrics", required=True)
    ap.add_argument("--out", default="cad-cases-out")
    ap.add_argument("--seeds", type=int, default=12)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--theta", default="30,35")
    ap.add_argument("--keep-failures", default="")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    print("| case | how | faces in | theta | faces out | min angle (meshmetrics) | reached | certified HD %bb | verdict "
          "| topology in -> out | self-int. in/out | s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for seed in range(args.first_seed, args.first_seed + args.seeds):
        pd, how = make_part(seed)
        src = os.path.join(args.out, f"cad{seed:03d}.stl")
        write_stl(pd, src)
        for theta in [float(t) for t in args.theta.split(",")]:
            dst = os.path.join(args.out, f"cad{seed:03d}_t{theta:g}.vtp")
            stats = dst + ".json"
            p = subprocess.run([args.ebremesh, src, dst, "--min-angle", str(theta), "--stats", stats, "--quiet"],
                               capture_output=True, text=True, timeout=1800)
            if p.returncode != 0:
                print(f"| cad{seed:03d} | {how} | {pd.GetNumberOfPolys()} | {theta:g} | failed rc={p.returncode}: "
                      f"{p.stderr.strip()[:120]} |")
                continue
            s = json.load(open(stats))
            m = json.loads(subprocess.run([args.meshmetrics, "--theta", str(theta), "--delta", "0.002", "--hd-error",
                                           "1e-6", "--no-cgal-bounded", "--no-approx", "--merge-duplicate-points",
                                           "--compact", src, dst], capture_output=True, text=True,
                                          timeout=3600).stdout)
            topo = []
            for k in ("input", "output"):
                mm, tt = m[k]["mesh"], m[k]["topology"]
                topo.append((mm["connected_components"], mm["boundary_loops"], mm["euler_characteristic"],
                             tt["non_manifold_edges"], tt["non_manifold_vertices"]))
            si = [m[k]["mesh"]["self_intersections"].get("intersecting_face_pairs", "?") for k in ("input", "output")]
            ang = m["output"]["angles"]["min_deg"]
            h = m["hausdorff"]
            kept = "kept" if topo[0] == topo[1] else f"{topo[0]} -> {topo[1]}"
            print(f"| cad{seed:03d} | {how} | {pd.GetNumberOfPolys()} | {theta:g} | {int(s['output_faces'])} | {ang:.2f} "
                  f"| {'yes' if s['reached_min_angle'] else 'no'} | {100 * h['summary']['upper_rel']:.4f} "
                  f"| {h['delta_check']['verdict']} | {kept} | {si[0]}/{si[1]} | {s['seconds']:.2f} |")
            sys.stdout.flush()
            bad = not s["reached_min_angle"] or (isinstance(si[1], int) and isinstance(si[0], int) and si[1] > si[0]) \
                or h["delta_check"]["verdict"] != "pass" or topo[0] != topo[1]
            if bad and args.keep_failures:
                os.makedirs(args.keep_failures, exist_ok=True)
                shutil.copy(src, args.keep_failures)
    return 0


if __name__ == "__main__":
    sys.exit(main())
