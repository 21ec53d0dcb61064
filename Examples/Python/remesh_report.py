#!/usr/bin/python3
"""Remesh a surface with vtkErrorBoundedRemesh and draw a report like Figure 1 of the paper.

    PYTHONPATH=<build or install>/lib/python3.11/site-packages \\
      /usr/bin/python3 Examples/Python/remesh_report.py [INPUT] [-o report.png] [--min-angle 30]
          [--hausdorff 0.002] [--absolute] [--no-simplification]

INPUT is a .ply, .vtp, .vtk, .stl or .obj surface; without it a UV sphere with bad pole triangles is
used. The figure has three panels: the histogram of all triangle angles of the input, the same for
the output (the target angle marked), and the distribution of the per-cell certified
ApproximationError relative to the bound. The summary (min angles, max error, vertex counts) is
printed and written into the figure title. Exit code 1 if the output breaks the error bound.
"""
import argparse
import os
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402

from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkTriangleFilter  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkSphereSource  # noqa: E402

from errorboundedremesh import vtkErrorBoundedRemesh  # noqa: E402


def read_surface(path):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".ply":
        from vtkmodules.vtkIOPLY import vtkPLYReader as Reader
    elif ext == ".vtp":
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader as Reader
    elif ext == ".vtk":
        from vtkmodules.vtkIOLegacy import vtkPolyDataReader as Reader
    elif ext == ".stl":
        from vtkmodules.vtkIOGeometry import vtkSTLReader as Reader
    elif ext == ".obj":
        from vtkmodules.vtkIOGeometry import vtkOBJReader as Reader
    else:
        sys.exit("unsupported input format: %s" % path)
    reader = Reader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def triangle_angles(pd):
    """All corner angles (degrees) of the triangles of pd, as one array."""
    tri = vtkTriangleFilter()
    tri.SetInputData(pd)
    tri.PassVertsOff()
    tri.PassLinesOff()
    tri.Update()
    t = tri.GetOutput()
    pts = vtk_to_numpy(t.GetPoints().GetData()).astype(float)
    conn = vtk_to_numpy(t.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    p = pts[conn]  # (n, 3, 3)
    out = []
    for i in range(3):
        u = p[:, (i + 1) % 3] - p[:, i]
        v = p[:, (i + 2) % 3] - p[:, i]
        c = np.einsum("ij,ij->i", u, v) / (np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1))
        out.append(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))
    return np.concatenate(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("input", nargs="?", help="surface file; default: a UV sphere")
    ap.add_argument("-o", "--output", default="remesh_report.png", help="figure file (.png, .pdf, .svg)")
    ap.add_argument("--min-angle", type=float, default=30.0)
    ap.add_argument("--hausdorff", type=float, default=0.002,
                    help="error bound, relative to the bbox diagonal unless --absolute")
    ap.add_argument("--absolute", action="store_true")
    ap.add_argument("--no-simplification", action="store_true")
    ap.add_argument("--save-mesh", help="also write the remeshed surface (.vtp)")
    a = ap.parse_args()

    if a.input:
        surface, name = read_surface(a.input), os.path.basename(a.input)
    else:
        src = vtkSphereSource()
        src.SetThetaResolution(32)
        src.SetPhiResolution(8)
        src.Update()
        surface, name = src.GetOutput(), "UV sphere 32x8"

    f = vtkErrorBoundedRemesh()
    f.SetInputData(surface)
    f.SetMinimumAngle(a.min_angle)
    f.SetMaximumHausdorffDistance(a.hausdorff)
    f.SetHausdorffDistanceMode(1 if a.absolute else 0)
    f.SetInitialSimplification(not a.no_simplification)
    f.Update()
    out = f.GetOutput()
    if out.GetNumberOfCells() == 0:
        sys.exit("the filter produced no output")

    before = triangle_angles(surface)
    after = triangle_angles(out)
    err = vtk_to_numpy(out.GetCellData().GetArray("ApproximationError"))
    bound = f.GetAbsoluteErrorBound()
    summary = ("%s: %d -> %d vertices; min angle %.2f -> %.2f deg (target %.1f, %s); "
               "max error %.3g <= bound %.3g" % (
                   name, surface.GetNumberOfPoints(), out.GetNumberOfPoints(), before.min(), after.min(),
                   a.min_angle, "reached" if f.GetReachedMinimumAngle() else "NOT reached", err.max(), bound))
    print(summary)

    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    bins = np.linspace(0, 180, 91)
    ax[0].hist(before, bins=bins, color="tab:gray")
    ax[0].set_title("Input: %d triangles, min angle %.2f" % (surface.GetNumberOfCells(), before.min()))
    ax[1].hist(after, bins=bins, color="tab:blue")
    ax[1].set_title("Output: %d triangles, min angle %.2f" % (out.GetNumberOfCells(), after.min()))
    for k in (0, 1):
        ax[k].axvline(a.min_angle, color="tab:red", ls="--", label="target %.0f" % a.min_angle)
        ax[k].set_xlabel("triangle angle (degrees)")
        ax[k].set_ylabel("number of angles")
        ax[k].set_xlim(0, 180)
        ax[k].legend()
    rel = err / bound if bound > 0 else err
    ax[2].hist(rel, bins=np.linspace(0, 1, 41), color="tab:green")
    ax[2].axvline(1.0, color="tab:red", ls="--", label="bound")
    ax[2].set_xlim(0, 1.05)
    ax[2].set_title("ApproximationError / bound (max %.3f)" % rel.max())
    ax[2].set_xlabel("certified cell error / bound (bound = %.3g)" % bound)
    ax[2].set_ylabel("number of output triangles")
    ax[2].legend()
    fig.suptitle(summary, fontsize=9)
    fig.tight_layout()
    fig.savefig(a.output, dpi=100)
    print("wrote", a.output)

    if a.save_mesh:
        from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
        w = vtkXMLPolyDataWriter()
        w.SetFileName(a.save_mesh)
        w.SetInputData(out)
        w.Write()

    if err.max() > bound:
        print("error bound broken", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
