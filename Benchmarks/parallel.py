#!/usr/bin/env python3
"""Time and per-rank peak memory of the filter in ParaView's parallel engine.

    python3 Benchmarks/parallel.py --plugin build-pv/lib/paraview-5.11/plugins/ErrorBoundedRemesh/ErrorBoundedRemesh.so \\
        [--meshes DIR] [--names m01_bunny,m23_igea,m02_dragon] [--ranks 1,2,4] [--min-angle 30]

For each mesh and rank count it runs
    mpiexec --bind-to none -n N /usr/bin/time -f ... pvbatch Benchmarks/parallel_run.py ...
whose pipeline is PLYReader -> RedistributeDataSet -> ExtractSurface -> ErrorBoundedRemesh (what a
user of a parallel pvserver has), and prints a Markdown table: the remesh filter's own update time
(the pipeline before it is updated first and not counted), every rank's peak resident memory
(/usr/bin/time's maximum resident set size of each pvbatch process, rank order not known), the faces
out, and the faces of the serial run (N = 1) for comparison. `--bind-to none`, as the README
says: rank 0 does the remeshing, on threads that need the cores Open MPI would bind to other ranks.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser()
ap.add_argument("--plugin", required=True)
ap.add_argument("--meshes", default=os.path.join(here, "..", "..", "shared", "meshes"))
ap.add_argument("--names", default="m01_bunny,m23_igea,m02_dragon")
ap.add_argument("--ranks", default="1,2,4")
ap.add_argument("--min-angle", type=float, default=30.0)
ap.add_argument("--hausdorff", type=float, default=0.002)
a = ap.parse_args()

rows = []
print("| mesh | input faces | ranks | remesh s | peak MiB per rank | faces out | vs 1 rank | θ reached |")
print("|---|---|---|---|---|---|---|---|")
sys.stdout.flush()
for name in a.names.split(","):
    path = os.path.join(a.meshes, name + ".ply")
    serial_faces = None
    for n in [int(r) for r in a.ranks.split(",")]:
        with tempfile.TemporaryDirectory() as tmp:
            result = os.path.join(tmp, "result.json")
            cmd = ["mpiexec", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-n", str(n), "/usr/bin/time", "-f",
                   "ebr-maxrss-kb %M", "pvbatch", os.path.join(here, "parallel_run.py"), a.plugin, path, result,
                   str(a.min_angle), str(a.hausdorff)]
            p = subprocess.run(cmd, capture_output=True, text=True)
            if p.returncode != 0 or not os.path.exists(result):
                print("| %s | | %d | failed (exit %d) | | | | |" % (name, n, p.returncode))
                sys.stderr.write(p.stdout[-3000:] + p.stderr[-3000:])
                continue
            r = json.load(open(result))
        rss = sorted((int(m) / 1024.0 for m in re.findall(r"ebr-maxrss-kb (\d+)", p.stderr)), reverse=True)
        if n == 1:
            serial_faces = r["faces_out"]
        ratio = "%.3f" % (r["faces_out"] / serial_faces) if serial_faces else ""
        print("| %s | %d | %d | %.2f | %s | %d | %s | %s |" % (
            name, r["faces_in"], n, r["seconds"], ", ".join("%.0f" % x for x in rss), r["faces_out"], ratio,
            "yes" if r["reached"] else "no (%.2f)" % r["achieved"]))
        sys.stdout.flush()
