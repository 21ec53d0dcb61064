"""A pvpython pipeline with the Error-Bounded Remesh filter of the ErrorBoundedRemesh plugin.

    PV_PLUGIN_PATH=<build-pv>/lib/paraview-5.11/plugins/ErrorBoundedRemesh \\
      pvpython Examples/ParaView/remesh_pipeline.py [--input mesh.ply] [--output out.vtp]
          [--min-angle 30] [--hausdorff 0.002] [--plugin path/to/ErrorBoundedRemesh.so]

The plugin is loaded from --plugin if given, else it must be autoloaded through PV_PLUGIN_PATH.
Without --input the source is a Sphere with bad pole triangles. The pipeline is
source -> Triangulate -> Error-Bounded Remesh, and the result
is written (.vtp) with the run summary printed. Exit code 1 if the filter breaks its error bound.
"""
import argparse
import sys

from paraview.simple import LoadPlugin, OpenDataFile, Sphere, Triangulate, SaveData, Delete
from paraview import servermanager

ap = argparse.ArgumentParser()
ap.add_argument("--input")
ap.add_argument("--output", default="remesh_pipeline.vtp")
ap.add_argument("--min-angle", type=float, default=30.0)
ap.add_argument("--hausdorff", type=float, default=0.002)
ap.add_argument("--plugin")
a = ap.parse_args()

if a.plugin:
    LoadPlugin(a.plugin, remote=False, ns=globals())
else:
    import paraview.simple
    paraview.simple._add_functions(globals())  # pick up proxies of autoloaded plugins
if "ErrorBoundedRemesh" not in globals():
    sys.exit("the ErrorBoundedRemesh plugin is not loaded: pass --plugin or set PV_PLUGIN_PATH")

source = OpenDataFile(a.input) if a.input else Sphere(ThetaResolution=32, PhiResolution=8)
triangles = Triangulate(Input=source)
remesh = ErrorBoundedRemesh(Input=triangles)  # noqa: F821 (defined by the plugin)
remesh.MinimumAngle = a.min_angle
remesh.MaximumHausdorffDistance = a.hausdorff
remesh.HausdorffDistanceMode = "Relative to bounding-box diagonal"
remesh.UpdatePipeline()
remesh.UpdatePropertyInformation()
SaveData(a.output, proxy=remesh)

out = servermanager.Fetch(remesh)
fd = out.GetFieldData()
# the summary values are numeric arrays; field data carried over from the input may hold others
for k in ("InputMinimumAngle", "AchievedMinimumAngle", "AchievedMaximumError", "HausdorffDistanceBound",
          "InputVertices", "OutputVertices"):
    if fd.GetArray(k) is not None:
        print("%-24s %g" % (k, fd.GetArray(k).GetValue(0)))
print("ReachedMinimumAngle      %d" % remesh.GetPropertyValue("ReachedMinimumAngle"))
print("wrote", a.output)
err = out.GetCellData().GetArray("ApproximationError").GetRange()[1]
bound = remesh.GetPropertyValue("AbsoluteErrorBound")
Delete(remesh)
Delete(triangles)
Delete(source)
if err > bound:
    print("remesh_pipeline: error bound broken (%g > %g)" % (err, bound))
    sys.exit(1)
print("remesh_pipeline: ok")
