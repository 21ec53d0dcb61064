"""errorboundedremesh: Python bindings of vtkErrorBoundedRemesh.

Error-bounded minimal-angle surface remeshing (Hu, Yan, Benes et al., TVCG 2017) as a VTK filter:

    from errorboundedremesh import vtkErrorBoundedRemesh
    f = vtkErrorBoundedRemesh()
    f.SetInputConnection(source.GetOutputPort())
    f.SetMinimumAngle(30)
    f.SetMaximumHausdorffDistance(0.002)   # relative to the bounding-box diagonal by default
    f.Update()

The wrapped extension module is `errorboundedremesh.vtkErrorBoundedRemeshFilters`; it needs the VTK
Python package `vtkmodules` of the same VTK build (on Debian: ParaView's VTK from python3-paraview).
"""
# Importing the base module first registers vtkPolyDataAlgorithm and friends with the wrapping.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .vtkErrorBoundedRemeshFilters import *  # noqa: F401,F403
from .vtkErrorBoundedRemeshFilters import vtkErrorBoundedRemesh

__all__ = ["vtkErrorBoundedRemesh"]
