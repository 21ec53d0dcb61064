#!/usr/bin/python3
"""Remesh a surface with vtkErrorBoundedRemesh and draw a report like Figure 1 of the paper.

    PYTHONPATH=<build or install>/lib/python3.11/site-packages \\
      /usr/bin/python3 Examples/Python/remesh_report.py [INPUT] [-o report.png] [--min-angle 30]
          [--hausdorff 0.002] [--absolute] [--no-simplification]

INPUT is a .ply, .vtp, .vtk, .stl or .obj surface; without it a UV sphere with bad pole triangles is
used. The figure, like Figures 1 and 2 of the paper: the input and the output surface, each
triangle coloured by its smallest angle (red below the target), with their creases drawn in black
when --feature-angle is given (the input's: edges whose faces meet at that angle or more and the
boundary; the output's: the filter's crease lines); then the histogram of all triangle angles of the
input, the same for the output (the target angle marked), and the distribution of the per-cell
certified ApproximationError relative to the bound. A surface of more than --draw-limit triangles
is not drawn (matplotlib draws every triangle). The summary (min angles, max error, vertex counts)
is printed and written into the figure title. Exit code 1 if the output breaks the error bound.

    [--feature-angle DEG] [--view ELEVATION AZIMUTH] [--draw-limit N]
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


def triangles_of(pd):
    """The points and the triangles (n x 3 point ids) of pd."""
    tri = vtkTriangleFilter()
    tri.SetInputData(pd)
    tri.PassVertsOff()
    tri.PassLinesOff()
    tri.Update()
    t = tri.GetOutput()
    pts = vtk_to_numpy(t.GetPoints().GetData()).astype(float)
    return pts, vtk_to_numpy(t.GetPolys().GetConnectivityArray()).reshape(-1, 3)


def corner_angles(pts, conn):
    """The corner angles (degrees) of the triangles conn (n x 3 point ids): a 3 x n array."""
    p = pts[conn]  # (n, 3, 3)
    out = []
    for i in range(3):
        u = p[:, (i + 1) % 3] - p[:, i]
        v = p[:, (i + 2) % 3] - p[:, i]
        c = np.einsum("ij,ij->i", u, v) / (np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1))
        out.append(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))
    return np.stack(out)


def face_min_angles(pts, conn):
    """The smallest corner angle (degrees) of each triangle."""
    return np.min(corner_angles(pts, conn), axis=0)


def crease_segments(pd):
    """The line cells of pd (the filter's crease output) as an array of segments (n x 2 x 3)."""
    if pd is None or pd.GetNumberOfLines() == 0:
        return np.zeros((0, 2, 3))
    pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(float)
    lines = pd.GetLines()
    offsets = vtk_to_numpy(lines.GetOffsetsArray())
    conn = vtk_to_numpy(lines.GetConnectivityArray())
    segs = []
    for c in range(len(offsets) - 1):
        ids = conn[offsets[c]:offsets[c + 1]]
        segs.extend((pts[ids[k]], pts[ids[k + 1]]) for k in range(len(ids) - 1))
    return np.array(segs).reshape(-1, 2, 3)


def input_creases(pd, angle):
    """The input's creases as the filter counts them: dihedral angle >= `angle`, and the boundary."""
    from vtkmodules.vtkFiltersCore import vtkFeatureEdges
    fe = vtkFeatureEdges()
    fe.SetInputData(pd)
    fe.SetFeatureAngle(angle)
    fe.FeatureEdgesOn()
    fe.BoundaryEdgesOn()
    fe.NonManifoldEdgesOff()
    fe.ManifoldEdgesOff()
    fe.ColoringOff()
    fe.Update()
    return crease_segments(fe.GetOutput())


def draw_surface(ax, pts, conn, angles, creases, target, title, limit, view):
    """One surface in a 3D panel: triangles coloured by their smallest angle, creases in black."""
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection
    ax.set_title(title, fontsize=9)
    ax.set_axis_off()
    if len(conn) > limit:
        ax.text2D(0.5, 0.5, "%d triangles: not drawn\n(--draw-limit %d)" % (len(conn), limit),
                  ha="center", va="center", transform=ax.transAxes)
        return None
    cmap = matplotlib.colormaps["viridis"]
    colors = cmap(np.clip(angles, 0, 60) / 60.0)
    colors[angles < target - 1e-9] = (0.85, 0.1, 0.1, 1.0)
    edges = (0, 0, 0, 0.25) if len(conn) <= 20000 else "face"
    ax.add_collection3d(Poly3DCollection(pts[conn], facecolors=colors, edgecolors=edges, linewidths=0.2))
    if len(creases):
        ax.add_collection3d(Line3DCollection(creases, colors="black", linewidths=1.2))
    lo, hi = pts[conn].reshape(-1, 3).min(axis=0), pts[conn].reshape(-1, 3).max(axis=0)
    mid, half = (lo + hi) / 2, max(hi - lo) / 2
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.view_init(elev=view[0], azim=view[1])
    try:
        ax.set_box_aspect(None, zoom=1.2)
    except TypeError:  # (matplotlib before 3.6: no zoom)
        pass
    return matplotlib.cm.ScalarMappable(norm=matplotlib.colors.Normalize(0, 60), cmap=cmap)


def triangle_angles(pd):
    """All corner angles (degrees) of the triangles of pd, as one array."""
    return corner_angles(*triangles_of(pd)).ravel()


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
    ap.add_argument("--feature-angle", type=float, default=0.0,
                    help="the filter's FeatureAngle (0: off); the creases are drawn")
    ap.add_argument("--view", type=float, nargs=2, default=(25.0, -60.0), metavar=("ELEVATION", "AZIMUTH"))
    ap.add_argument("--draw-limit", type=int, default=150000, help="draw surfaces of at most this many triangles")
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
    f.SetFeatureAngle(a.feature_angle)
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

    fig = plt.figure(figsize=(15, 10.5))
    grid = fig.add_gridspec(2, 6, height_ratios=(1.7, 1.0), hspace=0.15, left=0.05, right=0.97, bottom=0.06, top=0.93)
    ax = [fig.add_subplot(grid[1, 2 * k:2 * k + 2]) for k in range(3)]
    pin, cin = triangles_of(surface)
    pout, cout = triangles_of(out)
    creases_in = input_creases(surface, a.feature_angle) if a.feature_angle > 0 else np.zeros((0, 2, 3))
    creases_out = crease_segments(f.GetOutput(1))
    mappable = None
    for k, (pts, conn, creases, label) in enumerate((
            (pin, cin, creases_in, "Input"), (pout, cout, creases_out, "Output"))):
        s3 = fig.add_subplot(grid[0, 3 * k:3 * k + 3], projection="3d")
        title = "%s: %d triangles, coloured by their smallest angle" % (label, len(conn))
        if a.feature_angle > 0:
            title += "; %d crease segments" % len(creases)
        m = draw_surface(s3, pts, conn, face_min_angles(pts, conn), creases, a.min_angle, title,
                         a.draw_limit, a.view)
        mappable = mappable or m
    if mappable is not None:
        bar = fig.colorbar(mappable, ax=fig.axes[-2:], orientation="horizontal", shrink=0.35, pad=0.0, aspect=40)
        bar.set_label("smallest angle of the triangle (degrees; red: below the target %.0f)" % a.min_angle)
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
