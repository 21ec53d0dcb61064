"""A pvpython pipeline with the Error-Bounded Remesh filter of the ErrorBoundedRemesh plugin.

    PV_PLUGIN_PATH=<build-pv>/lib/paraview-5.11/plugins/ErrorBoundedRemesh \\
      pvpython Examples/ParaView/remesh_pipeline.py [--input mesh.ply] [--output out.vtp]
          [--min-angle 30] [--hausdorff 0.002] [--plugin path/to/ErrorBoundedRemesh.so]

The plugin is loaded from --plugin if given, else it must be autoloaded through PV_PLUGIN_PATH.
Without --input the source is a Sphere with bad pole triangles. The pipeline is
source -> Triangulate -> Error-Bounded Remesh, and the result
is written (.vtp) with the run summary printed. Exit code 1 if the filter breaks its error bound.

On several MPI ranks (`mpiexec -n 4 pvbatch Examples/ParaView/remesh_pipeline.py ...`, or a
pvserver started with mpiexec) the source is first spread over the ranks (RedistributeDataSet,
then ExtractSurface), as a large surface is in a parallel session; the filter puts the pieces
together again and returns one remeshed surface.
"""
import argparse
import sys

from paraview.simple import (LoadPlugin, OpenDataFile, Sphere, Triangulate, Delete,
                             RedistributeDataSet, ExtractSurface)
from paraview import servermanager
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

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
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
stages = [source]
if ranks > 1:
    stages.append(RedistributeDataSet(Input=stages[-1]))
    stages.append(ExtractSurface(Input=stages[-1]))
stages.append(Triangulate(Input=stages[-1]))
remesh = ErrorBoundedRemesh(Input=stages[-1])  # noqa: F821 (defined by the plugin)
remesh.MinimumAngle = a.min_angle
remesh.MaximumHausdorffDistance = a.hausdorff
remesh.HausdorffDistanceMode = "Relative to bounding-box diagonal"
remesh.UpdatePipeline()
remesh.UpdatePropertyInformation()

# (Fetch brings every rank's output here; SaveData would want .pvtp on several ranks)
out = servermanager.Fetch(remesh)
writer = vtkXMLPolyDataWriter()
writer.SetFileName(a.output)
writer.SetInputData(out)
writer.Write()
print("ranks                    %d" % ranks)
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
for stage in reversed(stages):
    Delete(stage)
if err > bound:
    print("remesh_pipeline: error bound broken (%g > %g)" % (err, bound))
    sys.exit(1)
print("remesh_pipeline: ok")
