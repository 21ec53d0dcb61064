"""One run of Benchmarks/parallel.py (under mpiexec ... pvbatch):

    pvbatch parallel_run.py PLUGIN.so MESH.ply RESULT.json MIN_ANGLE RELATIVE_BOUND

Updates PLYReader -> RedistributeDataSet -> ExtractSurface first, then times the update of the
ErrorBoundedRemesh filter alone, and writes faces in and out, the time and the results to RESULT.json.
"""
import json
import sys
import time

from paraview import servermanager
from paraview.simple import LoadPlugin, PLYReader, RedistributeDataSet, ExtractSurface

plugin, mesh, result, theta, bound = sys.argv[1:6]
LoadPlugin(plugin, remote=False, ns=globals())
reader = PLYReader(FileNames=[mesh])
surface = ExtractSurface(Input=RedistributeDataSet(Input=reader))
surface.UpdatePipeline()
remesh = ErrorBoundedRemesh(Input=surface)  # noqa: F821 (defined by LoadPlugin)
remesh.MinimumAngle = float(theta)
remesh.MaximumHausdorffDistance = float(bound)
remesh.HausdorffDistanceMode = "Relative to bounding-box diagonal"
t0 = time.perf_counter()
remesh.UpdatePipeline()
seconds = time.perf_counter() - t0
remesh.UpdatePropertyInformation()
faces_in = surface.GetDataInformation().GetNumberOfCells()
faces_out = remesh.GetDataInformation().GetNumberOfCells()
json.dump({"faces_in": faces_in, "faces_out": faces_out, "seconds": seconds,
           "reached": int(remesh.GetPropertyValue("ReachedMinimumAngle")),
           "achieved": remesh.GetPropertyValue("AchievedMinimumAngle")}, open(result, "w"))
