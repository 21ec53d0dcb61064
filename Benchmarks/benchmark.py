#!/usr/bin/env python3
"""Benchmark of ebremesh: prints a Markdown table (input, parameters, #V in and out, achieved minimum
angle, measured error, time, peak memory).

  Benchmarks/benchmark.py --ebremesh build/bin/ebremesh [--meshes DIR] [--meshmetrics PATH]
                          [--set quick|issue|shared] [--out DIR] [--threads N]

Times are wall-clock seconds of the whole ebremesh process (read, remesh, write); peak memory is the
process's maximum resident set size (os.wait4); the threads the runs used are printed after the table. "error" is the filter's own certified two-sided bound;
with --meshmetrics (the independent CGAL-based checker) its certified upper bound and verdict are added,
measured against the input as the filter sees it (exact duplicate points welded, triangles that repeat
a point or another triangle left out: cleaned_copy(), written beside the outputs), with the topology
(components, boundary loops, Euler characteristic, orientability, non-manifold edges and points) and
the intersecting face pairs of both.
Sets: quick (elephant, bunny), issue (the benchmark table: twelve meshes at 30, 35 and 40 degrees,
homer at 0.15%), shared (every .ply of --meshes at 30, 35 and 40 degrees).
Not part of the test suite: timings belong in a table, not in assertions.
"""
import argparse
import json
import os
import subprocess
import sys
import time

SETS = {
    # (mesh file, theta, delta in % of the bounding-box diagonal)
    "quick": [("m07_elephant.ply", 30, 0.2), ("m01_bunny.ply", 30, 0.2)],
    "issue": [(m, t, 0.2) for t in (30, 35, 40) for m in (
        "m05_fandisk.ply", "m07_elephant.ply", "m09_max_planck_10k.ply", "m10_lion_head.ply",
        "m13_mask.ply", "m14_eight.ply", "m16_fertility.ply", "m17_torus_knot.ply", "m28_homer.ply",
        "m31_spot.ply", "m01_bunny.ply", "m03_armadillo.ply")]
    + [("m28_homer.ply", 35, 0.15), ("m28_homer.ply", 40, 0.15)],
    # every mesh of ../shared/meshes (filled in from the directory) at 30, 35 and 40 degrees
    "shared": [],
}


def cleaned_copy(src, dst):
    """The input as the filter sees it, for the checker's topology and crossing counts: exact duplicate
    points welded, triangles that repeat a point or another triangle (either orientation) left out,
    as the filter's documented repair does (an independent implementation, with VTK and numpy)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkIOPLY import vtkPLYReader
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    from vtkmodules.vtkFiltersCore import vtkTriangleFilter
    r = vtkPLYReader()
    r.SetFileName(src)
    t = vtkTriangleFilter()
    t.SetInputConnection(r.GetOutputPort())
    t.Update()
    pd = t.GetOutput()
    pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)
    tri = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    uniq, inverse = np.unique(pts, axis=0, return_inverse=True)
    tri = inverse.reshape(-1)[tri]
    keep = (tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 0] != tri[:, 2])
    tri = tri[keep]
    _, first = np.unique(np.sort(tri, axis=1), axis=0, return_index=True)
    tri = tri[np.sort(first)]
    out = vtkPolyData()
    p = vtkPoints()
    p.SetDataTypeToDouble()
    p.SetNumberOfPoints(len(uniq))
    for i, x in enumerate(uniq):
        p.SetPoint(i, x)
    out.SetPoints(p)
    cells = vtkCellArray()
    offsets = numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(tri) + 1, 3, dtype=np.int64), deep=True)
    conn = numpy_to_vtkIdTypeArray(tri.reshape(-1).astype(np.int64), deep=True)
    cells.SetData(offsets, conn)
    out.SetPolys(cells)
    w = vtkXMLPolyDataWriter()
    w.SetFileName(dst)
    w.SetInputData(out)
    w.Write()


def shared_set(meshes_dir):
    files = sorted(f for f in os.listdir(meshes_dir) if f.endswith(".ply"))
    return [(m, t, 0.2) for t in (30, 35, 40) for m in files]


def run_measured(cmd, timeout):
    """Runs cmd, returns (rc, seconds, peak RSS in MiB, stdout, stderr)."""
    t0 = time.monotonic()
    out_r, out_w = os.pipe()
    err_r, err_w = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.dup2(out_w, 1)
        os.dup2(err_w, 2)
        os.close(out_r)
        os.close(err_r)
        os.execvp(cmd[0], cmd)
    os.close(out_w)
    os.close(err_w)
    chunks = {out_r: [], err_r: []}
    import selectors
    sel = selectors.DefaultSelector()
    sel.register(out_r, selectors.EVENT_READ)
    sel.register(err_r, selectors.EVENT_READ)
    open_fds = 2
    deadline = t0 + timeout
    while open_fds:
        for key, _ in sel.select(timeout=max(0.1, deadline - time.monotonic())):
            data = os.read(key.fd, 65536)
            if not data:
                sel.unregister(key.fd)
                os.close(key.fd)
                open_fds -= 1
            else:
                chunks[key.fd].append(data)
        if time.monotonic() > deadline:
            os.kill(pid, 9)
    _, status, usage = os.wait4(pid, 0)
    secs = time.monotonic() - t0
    rc = os.waitstatus_to_exitcode(status)
    return rc, secs, usage.ru_maxrss / 1024.0, b"".join(chunks[out_r]).decode(), b"".join(chunks[err_r]).decode()


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--clean-copy":
        cleaned_copy(sys.argv[2], sys.argv[3])
        return 0
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ebremesh", default="build/bin/ebremesh")
    here = os.path.dirname(os.path.abspath(__file__))
    default_meshes = os.path.normpath(os.path.join(here, "..", "..", "shared", "meshes"))
    ap.add_argument("--meshes", default=default_meshes)
    ap.add_argument("--meshmetrics", default="")
    ap.add_argument("--set", default="quick", choices=sorted(SETS))
    ap.add_argument("--out", default="benchmark-out")
    ap.add_argument("--timeout", type=float, default=1800)
    ap.add_argument("--format", default="vtp", choices=["vtp", "ply"],
                    help="output format: vtp (default) keeps the double-precision points the guarantees are "
                         "about; ply stores 32-bit floats, whose rounding can make near-degenerate faces cross")
    ap.add_argument("--only", default="", help="comma-separated mesh files: run only these of the set")
    ap.add_argument("--threads", default="", help="ebremesh --threads (default: ebremesh's, the machine's "
                                                  "hardware threads, at most 2); the outputs do not depend on it")
    ap.add_argument("--hd-error", default="1e-6",
                    help="meshmetrics --hd-error (fraction of the diagonal); our outputs sit close to the bound, "
                         "so 1e-5 often leaves the verdict undecided")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = []
    header = ("| input | theta | delta %bb | #V in | #V out | #F out | min angle | reached | error %bb (own) "
              + ("| min angle (meshmetrics) | error %bb (meshmetrics, certified upper) | verdict | topology kept "
                 "| self-int. in/out "
                 if args.meshmetrics else "")
              + "| time s | peak MiB |")
    print(header)
    print("|" + "---|" * (header.count("|") - 1))
    sys.stdout.flush()
    only = set(filter(None, args.only.split(",")))
    threads_used = set()
    cases = shared_set(args.meshes) if args.set == "shared" else SETS[args.set]
    for mesh, theta, delta in cases:
        if only and mesh not in only:
            continue
        src = os.path.join(args.meshes, mesh)
        if not os.path.exists(src):
            print(f"| {mesh} | {theta} | {delta} | missing | | | | | |")
            continue
        stem = f"{os.path.splitext(mesh)[0]}_t{theta}_d{delta}"
        dst = os.path.join(args.out, stem + "." + args.format)
        stats = os.path.join(args.out, stem + ".json")
        rc, secs, rss, out, err = run_measured(
            [args.ebremesh, src, dst, "--min-angle", str(theta), "--max-error", str(delta),
             "--stats", stats, "--quiet"] + (["--threads", args.threads] if args.threads else []), args.timeout)
        if rc != 0:
            print(f"| {mesh} | {theta} | {delta} | failed rc={rc} {err.strip()[:80]} |")
            continue
        s = json.load(open(stats))
        if s.get("threads") is not None:
            threads_used.add(int(s["threads"]))
        diag = s["error_bound_abs"] / (delta / 100.0)
        row = (f"| {mesh} | {theta} | {delta} | {int(s['input_vertices'])} | {int(s['output_vertices'])} "
               f"| {int(s['output_faces'])} | {s['achieved_min_angle_deg']:.2f} | "
               f"{'yes' if s['reached_min_angle'] else 'no'} | {100 * s['achieved_max_error_abs'] / diag:.4f} ")
        if args.meshmetrics:
            # (against the input as the filter sees it: welded, duplicate and repeated-point triangles
            # out; the same surface, so the same distances)
            clean = os.path.join(args.out, os.path.splitext(mesh)[0] + "_input_cleaned.vtp")
            if not os.path.exists(clean):
                # (in a process of its own: its VTK and numpy would otherwise be in this one's memory,
                # which Linux counts in every later child's peak, fork to exec)
                subprocess.run([sys.executable, os.path.abspath(__file__), "--clean-copy", src, clean], check=True)
            mrc, _, _, mout, _ = run_measured(
                [args.meshmetrics, "--theta", str(theta), "--delta", str(delta / 100.0), "--hd-error",
                 args.hd_error, "--no-cgal-bounded", "--no-approx", "--compact", clean, dst], args.timeout)
            try:
                m = json.loads(mout)
                h = m["hausdorff"]
                topo = []
                for k in ("input", "output"):
                    mm, tt = m[k]["mesh"], m[k]["topology"]
                    # (a non-manifold input must keep exactly its non-manifold edges and points)
                    topo.append((mm["connected_components"], mm["boundary_loops"], mm["euler_characteristic"],
                                 mm["orientable_without_duplication"],
                                 tt["non_manifold_edges"], tt["non_manifold_vertices"]))
                kept = "yes" if topo[0] == topo[1] else f"NO {topo[0]} -> {topo[1]}"
                si = [m[k]["mesh"]["self_intersections"].get("intersecting_face_pairs", "?") for k in ("input", "output")]
                row += (f"| {m['output']['angles']['min_deg']:.2f} | {100 * h['summary']['upper_rel']:.4f} | {h['delta_check']['verdict']} | {kept} "
                        f"| {si[0]}/{si[1]} ")
            except Exception:  # noqa: BLE001 - a checker failure is reported in the table
                row += f"| checker failed rc={mrc} | | | | "

        row += f"| {secs:.2f} | {rss:.0f} |"
        print(row)
        sys.stdout.flush()
    print(f"\nthreads used: {', '.join(str(t) for t in sorted(threads_used)) or 'unknown'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
