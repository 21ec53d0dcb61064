"""pvbatch rendering test (needs an X display: run under xvfb-run -a).

    pvbatch TestPluginRender.py PLUGIN.so BASELINE.png OUTPUT.png [--threshold T] [--update-baseline]

Renders Error-Bounded Remesh of a Sphere (32x8) as a plain lit Surface (no edges, one color: the
image depends on the surface, which the error bound pins down, not on the exact triangulation, which
any change of the algorithm moves), from a fixed camera at 400x400, saves OUTPUT.png and compares it to
BASELINE.png with vtkImageDifference (ParaView's usual image test metric). Fails when the
thresholded error exceeds T (default 10, the value ParaView's own tests use). --update-baseline
writes OUTPUT.png over BASELINE.png (after a deliberate change of the algorithm's output).
"""
import shutil
import sys

from paraview.simple import (LoadPlugin, Sphere, Show, Render, SaveScreenshot, GetActiveViewOrCreate,
                             ColorBy, Delete)

plugin, baseline, output = sys.argv[1:4]
threshold = float(sys.argv[sys.argv.index("--threshold") + 1]) if "--threshold" in sys.argv else 10.0

LoadPlugin(plugin, remote=False, ns=globals())
src = Sphere(ThetaResolution=32, PhiResolution=8, Radius=1.0)
remesh = ErrorBoundedRemesh(Input=src)  # noqa: F821
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [400, 400]
view.OrientationAxesVisibility = 0
view.Background = [1.0, 1.0, 1.0]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
disp = Show(remesh, view)
disp.SetRepresentationType("Surface")
ColorBy(disp, None)
disp.AmbientColor = [0.3, 0.5, 0.8]
disp.DiffuseColor = [0.3, 0.5, 0.8]
view.CameraPosition = [2.2, 3.0, 3.6]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraParallelProjection = 0
view.CameraViewAngle = 30
Render(view)
SaveScreenshot(output, view, ImageResolution=[400, 400])
Delete(disp)
Delete(view)  # before exit, or pvbatch may end with GLXBadContext
del view

if "--update-baseline" in sys.argv:
    shutil.copyfile(output, baseline)
    print("baseline updated:", baseline)
    sys.exit(0)

from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
from vtkmodules.vtkImagingCore import vtkImageDifference  # noqa: E402

readers = []
for path in (output, baseline):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    readers.append(r)
dims = [r.GetOutput().GetDimensions() for r in readers]
if dims[0] != dims[1]:
    print("FAIL: image sizes differ", dims)
    sys.exit(1)
diff = vtkImageDifference()
diff.SetInputConnection(readers[0].GetOutputPort())
diff.SetImageConnection(readers[1].GetOutputPort())
diff.Update()
err = diff.GetThresholdedError()
print("image difference (thresholded) %.3f, threshold %.3f" % (err, threshold))
if err > threshold:
    print("FAIL: rendering differs from the baseline", baseline)
    sys.exit(1)
print("rendering matches the baseline")
