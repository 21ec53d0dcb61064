#!/usr/bin/env pvpython
"""Creases kept or not: the feature-preserving mode against the mode off.

    pvpython Benchmarks/features.py --ebremesh build/bin/ebremesh [--meshes DIR]
        [--names m05_fandisk,m06_rockerarm,m20_gearwheel_stl,m22_thingi10k_43149] [--extra a.stl,b.ply]
        [--min-angle 30] [--feature-angle 45]

For each mesh it runs `ebremesh` twice (`--feature-angle 0` and `--feature-angle A`, δ = 0.2% of
the diagonal, writing .vtp) and measures the creases with code of its own, the way the issue did:
creases are the edges whose dihedral angle is at least A, and the boundary (vtkFeatureEdges, so not
the filter's own detection), on the input and on each output; samples every δ/4 along each set are
measured against the other set. Columns: crease length in diagonals, the share of input crease
samples within δ of an output crease and their median distance in δ, the same from output to
input with the farthest, and θ reached, the certified bound, faces and seconds of each run.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkCommonDataModel import vtkStaticCellLocator, vtkGenericCell
from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkFiltersCore import vtkFeatureEdges, vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser()
ap.add_argument("--ebremesh", required=True)
ap.add_argument("--meshes", default=os.path.join(here, "..", "..", "shared", "meshes"))
ap.add_argument("--names", default="m05_fandisk,m06_rockerarm,m20_gearwheel_stl,m22_thingi10k_43149")
ap.add_argument("--extra", default="", help="more surfaces (paths), e.g. Testing/Data/cad_*.stl")
ap.add_argument("--min-angle", type=float, default=30.0)
ap.add_argument("--feature-angle", type=float, default=45.0)
a = ap.parse_args()


def read(path):
    ext = path.rsplit(".", 1)[-1].lower()
    r = {"ply": vtkPLYReader, "stl": vtkSTLReader, "vtp": vtkXMLPolyDataReader}[ext]()
    r.SetFileName(path)
    r.Update()
    clean = vtkCleanPolyData()  # (exact duplicates welded, as the filter does; STL is a soup)
    clean.SetTolerance(0.0)
    clean.SetInputData(r.GetOutput())
    tri = vtkTriangleFilter()
    tri.SetInputConnection(clean.GetOutputPort())
    tri.Update()
    return tri.GetOutput()


def creases(pd, angle):
    f = vtkFeatureEdges()
    f.SetInputData(pd)
    f.SetFeatureAngle(angle)
    f.FeatureEdgesOn()
    f.BoundaryEdgesOn()
    f.NonManifoldEdgesOff()
    f.ManifoldEdgesOff()
    f.Update()
    return f.GetOutput()


def samples(lines, step):
    pts = []
    length = 0.0
    for c in range(lines.GetNumberOfCells()):
        ids = lines.GetCell(c).GetPointIds()
        p, q = lines.GetPoint(ids.GetId(0)), lines.GetPoint(ids.GetId(1))
        l = math.dist(p, q)
        length += l
        n = max(1, int(math.ceil(l / step)))
        for k in range(n + 1):
            t = k / n
            pts.append([p[i] + t * (q[i] - p[i]) for i in range(3)])
    return pts, length


def distances(pts, lines):
    if lines.GetNumberOfCells() == 0:
        return [math.inf] * len(pts)
    loc = vtkStaticCellLocator()
    loc.SetDataSet(lines)
    loc.BuildLocator()
    cell, cp = vtkGenericCell(), [0.0, 0.0, 0.0]
    cid, sub, d2 = reference(0), reference(0), reference(0.0)
    out = []
    for x in pts:
        loc.FindClosestPoint(x, cp, cell, cid, sub, d2)
        out.append(math.sqrt(float(d2)))
    return out


def median(v):
    s = sorted(v)
    return s[len(s) // 2] if s else float("nan")


paths = [os.path.join(a.meshes, n + ".ply") for n in a.names.split(",") if n]
paths += [p for p in a.extra.split(",") if p]
print("| mesh | mode | θ reached | bound ok | faces out | s | crease length (diag) in/out | in within δ | median in→out (δ) "
      "| out within δ | median out→in (δ) | farthest out→in (δ) |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for path in paths:
    name = os.path.splitext(os.path.basename(path))[0]
    src = read(path)
    b = src.GetBounds()
    diag = math.sqrt(sum((b[2 * i + 1] - b[2 * i]) ** 2 for i in range(3)))
    delta = 0.002 * diag
    cin = creases(src, a.feature_angle)
    pin, lin = samples(cin, delta / 4)
    for fa in (0.0, a.feature_angle):
        with tempfile.TemporaryDirectory() as tmp:
            out, stats = os.path.join(tmp, "out.vtp"), os.path.join(tmp, "stats.json")
            p = subprocess.run([a.ebremesh, path, out, "--min-angle", str(a.min_angle), "--max-error", "0.2",
                                "--feature-angle", str(fa), "--stats", stats, "--quiet"], capture_output=True, text=True)
            if p.returncode != 0:
                print("| %s | %g | failed: %s |" % (name, fa, p.stderr.strip()[:200]))
                continue
            st = json.load(open(stats))
            res = read(out)
        cout = creases(res, a.feature_angle)
        pout, lout = samples(cout, delta / 4)
        din, dout = distances(pin, cout), distances(pout, cin)
        within = lambda v: 100.0 * sum(1 for x in v if x <= delta) / len(v) if v else float("nan")
        print("| %s | %s | %s | %s | %d | %.2f | %.2f / %.2f | %.1f%% | %.2f | %.1f%% | %.2f | %.1f |" % (
            name, "off" if fa == 0 else "%g°" % fa,
            "yes" if st["achieved_min_angle_deg"] >= a.min_angle else "%.2f" % st["achieved_min_angle_deg"],
            "yes" if st["achieved_max_error_abs"] <= st["error_bound_abs"] else "NO", st["output_faces"],
            st["seconds"], lin / diag, lout / diag, within(din), median(din) / delta, within(dout),
            median(dout) / delta, (max(dout) if dout else 0) / delta))
        sys.stdout.flush()
