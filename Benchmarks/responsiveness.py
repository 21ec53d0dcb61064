#!/usr/bin/env python3
"""How responsive a long run is: the gaps between progress events, and how soon an abort returns.

    PYTHONPATH=build/lib/python3.11/site-packages /usr/bin/python3 Benchmarks/responsiveness.py \\
        MESH.ply [--abort-after 10] [--min-angle 30]

Run 1 remeshes MESH with a progress observer and prints the largest gap between two progress
events (and between the start and the first, the last and the end). Run 2 sets AbortExecute from
the observer at the first progress event after --abort-after seconds and prints how long Update()
took to return after that.
"""
import argparse
import time

from errorboundedremesh import vtkErrorBoundedRemesh
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOPLY import vtkPLYReader

ap = argparse.ArgumentParser()
ap.add_argument("mesh")
ap.add_argument("--abort-after", type=float, default=10.0)
ap.add_argument("--min-angle", type=float, default=30.0)
a = ap.parse_args()

reader = vtkPLYReader()
reader.SetFileName(a.mesh)
reader.Update()
surface = reader.GetOutput()


def run(abort_after):
    f = vtkErrorBoundedRemesh()
    f.SetInputData(surface)
    f.SetMinimumAngle(a.min_angle)
    events = []
    state = {"abort_at": None}

    def on_progress(obj, _event):
        now = time.perf_counter()
        events.append((now, obj.GetProgress()))
        if abort_after is not None and state["abort_at"] is None and now - t0 >= abort_after:
            state["abort_at"] = now
            obj.SetAbortExecute(1)

    f.AddObserver(vtkCommand.ProgressEvent, on_progress)
    t0 = time.perf_counter()
    f.Update()
    t1 = time.perf_counter()
    return f, t0, t1, events, state["abort_at"]


f, t0, t1, events, _ = run(None)
stamps = [(t0, 0.0)] + events + [(t1, 1.0)]
gaps = sorted(((b[0] - c[0], c[0] - t0, c[1]) for b, c in zip(stamps[1:], stamps[:-1])), reverse=True)
print("full run: %.1f s, %d progress events, reached %d; largest gaps:" % (
    t1 - t0, len(events), f.GetReachedMinimumAngle()))
for gap, at, progress in gaps[:3]:
    print("  %.3f s from %.2f s (progress %.3f)" % (gap, at, progress))
f, t0, t1, events, abort_at = run(a.abort_after)
if abort_at is None:
    print("abort: the run ended (%.1f s) before %.1f s" % (t1 - t0, a.abort_after))
else:
    print("abort requested at %.2f s, Update() returned %.3f s later (%d cells out)" % (
        abort_at - t0, t1 - abort_at, f.GetOutput().GetNumberOfCells()))
