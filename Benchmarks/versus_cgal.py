#!/usr/bin/env python3
"""ebremesh side by side with what a user would pick instead: CGAL's isotropic remeshing.

  Benchmarks/versus_cgal.py --ebremesh build/bin/ebremesh [--meshes DIR] [--repeat N]
                            [--only a.ply,b.ply] [--threads N] [--cgal PATH]

For each mesh, alternately: one `ebremesh` process (θ, δ as listed, writing .vtp) and one process of
Benchmarks/cgal (CGAL 5.5's Polygon_mesh_processing::isotropic_remeshing, 5 iterations, target
edge 0.5% of the bounding-box diagonal; it guarantees no angle and no distance), repeated --repeat
times (default 3); the table shows the median of each. Times are wall-clock seconds of the whole
process (read, remesh, write for ebremesh; read, repair, remesh for CGAL), peak memory its maximum
resident set size (os.wait4). "ratio" is ebremesh's time over CGAL's: below 1.0 ebremesh is faster.

The CGAL driver is built on first use into --cgal-build (default ./build-cgal-bench; Debian:
apt-get install libcgal-dev); neither the library nor the tool depends on CGAL.
Not part of the test suite: timings belong in a table, not in assertions.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark import run_measured  # noqa: E402

# (mesh file, theta, delta in % of the bounding-box diagonal): the table of the speed issue
MESHES = [("m31_spot.ply", 30, 0.2), ("m07_elephant.ply", 30, 0.2), ("m01_bunny.ply", 30, 0.2),
          ("m03_armadillo.ply", 30, 0.2), ("m26_horse.ply", 30, 0.2), ("m25_nefertiti.ply", 30, 0.2),
          ("m23_igea.ply", 30, 0.2), ("m02_dragon.ply", 30, 0.2), ("m28_homer.ply", 35, 0.15)]


def build_cgal_driver(build_dir):
    here = os.path.dirname(os.path.abspath(__file__))
    exe = os.path.join(build_dir, "cgal_isotropic")
    if not os.path.exists(exe):
        subprocess.run(["cmake", "-S", os.path.join(here, "cgal"), "-B", build_dir,
                        "-DCMAKE_BUILD_TYPE=Release"], check=True, stdout=subprocess.DEVNULL)
        subprocess.run(["cmake", "--build", build_dir, "-j", "2"], check=True, stdout=subprocess.DEVNULL)
    return exe


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ebremesh", default="build/bin/ebremesh")
    ap.add_argument("--meshes", default="../shared/meshes")
    ap.add_argument("--cgal", help="a built cgal_isotropic (else built into --cgal-build)")
    ap.add_argument("--cgal-build", default="build-cgal-bench")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--only", help="comma-separated mesh files")
    ap.add_argument("--threads", type=int, help="ebremesh --threads N (default: its own)")
    ap.add_argument("--out", default="benchmark-out/versus-cgal")
    ap.add_argument("--timeout", type=float, default=1800)
    args = ap.parse_args()
    cgal = args.cgal or build_cgal_driver(os.path.abspath(args.cgal_build))
    os.makedirs(args.out, exist_ok=True)
    meshes = [m for m in MESHES if not args.only or m[0] in args.only.split(",")]
    print("| mesh | θ | δ %bb | input faces | faces out | θ reached | `ebremesh` s | peak MiB | KB per input face "
          "| CGAL iso s | CGAL peak MiB | CGAL faces out | CGAL min angle | ratio |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, theta, delta in meshes:
        path = os.path.join(args.meshes, name)
        stem = os.path.splitext(name)[0]
        stats_path = os.path.join(args.out, f"{stem}-{theta}-{delta}.json")
        ebr_cmd = [args.ebremesh, path, os.path.join(args.out, f"{stem}-{theta}-{delta}.vtp"),
                   "--min-angle", str(theta), "--max-error", str(delta), "--stats", stats_path, "--quiet"]
        if args.threads:
            ebr_cmd += ["--threads", str(args.threads)]
        ebr_t, ebr_m, cg_t, cg_m = [], [], [], []
        cg = {}
        for _ in range(args.repeat):
            rc, secs, peak, _, err = run_measured(ebr_cmd, args.timeout)
            if rc != 0:
                sys.exit(f"ebremesh failed on {name} (exit {rc}): {err.strip()}")
            ebr_t.append(secs)
            ebr_m.append(peak)
            rc, secs, peak, out, err = run_measured([cgal, path], args.timeout)
            if rc != 0:
                sys.exit(f"cgal_isotropic failed on {name} (exit {rc}): {err.strip()}")
            cg_t.append(secs)
            cg_m.append(peak)
            cg = json.loads(out.strip().splitlines()[-1])
        with open(stats_path) as f:
            st = json.load(f)
        faces_in = cg["faces_in"]
        t_e, t_c = statistics.median(ebr_t), statistics.median(cg_t)
        m_e = statistics.median(ebr_m)
        print(f"| {stem} | {theta} | {delta} | {faces_in:,} | {int(st['output_faces']):,} | "
              f"{'yes' if st['reached_min_angle'] else 'no (%.2f)' % st['achieved_min_angle_deg']} | "
              f"{t_e:.2f} | {m_e:.0f} | {m_e * 1024 / faces_in:.2f} | {t_c:.2f} | "
              f"{statistics.median(cg_m):.0f} | {cg['faces_out']:,} | {cg['min_angle_deg']:.1f} | "
              f"{t_e / t_c:.2f}x |", flush=True)
    print(f"\n(median of {args.repeat} alternated runs of each; ebremesh threads: "
          f"{args.threads or 'its default'}; CGAL is single-threaded)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
