#!/usr/bin/env python3
"""Writes the seed files of the file-level fuzz target (Testing/Fuzz/files; run with Debian's
/usr/bin/python3, VTK's modules): a small surface (an octahedron with one point and cell array) in
every format ebremesh reads, ASCII and binary where the format has both. Each file's first byte is
its format for the target (FuzzFiles.cxx: 0 vtp, 1 vtk, 2 ply, 3 stl, 4 obj). The files are
committed; this script says how they were made.
"""
import os
import sys
import tempfile

from vtkmodules.vtkCommonCore import vtkFloatArray, vtkStringArray
from vtkmodules.vtkFiltersSources import vtkPlatonicSolidSource
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "files")
os.makedirs(here, exist_ok=True)
src = vtkPlatonicSolidSource()
src.SetSolidTypeToOctahedron()
src.Update()
pd = src.GetOutput()
a = vtkFloatArray()
a.SetName("height")
for i in range(pd.GetNumberOfPoints()):
    a.InsertNextValue(pd.GetPoint(i)[2])
pd.GetPointData().AddArray(a)


def emit(name, code, writer, setup=None):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "f" + os.path.splitext(name)[1])
        w = writer()
        w.SetFileName(path)
        w.SetInputData(pd)
        if setup:
            setup(w)
        w.Write()
        body = open(path, "rb").read()
    with open(os.path.join(here, name), "wb") as f:
        f.write(bytes([code]) + body)
    print(name, len(body) + 1, "bytes")


emit("octahedron_ascii.vtp", 0, vtkXMLPolyDataWriter, lambda w: w.SetDataModeToAscii())
emit("octahedron_appended.vtp", 0, vtkXMLPolyDataWriter, lambda w: w.SetDataModeToAppended())
emit("octahedron_ascii.vtk", 1, vtkPolyDataWriter, lambda w: w.SetFileTypeToASCII())
emit("octahedron_binary.vtk", 1, vtkPolyDataWriter, lambda w: w.SetFileTypeToBinary())
emit("octahedron_ascii.ply", 2, vtkPLYWriter, lambda w: w.SetFileTypeToASCII())
emit("octahedron_binary.ply", 2, vtkPLYWriter, lambda w: w.SetFileTypeToBinary())
emit("octahedron_ascii.stl", 3, vtkSTLWriter, lambda w: w.SetFileTypeToASCII())
emit("octahedron_binary.stl", 3, vtkSTLWriter, lambda w: w.SetFileTypeToBinary())
emit("octahedron.obj", 4, vtkOBJWriter)
# legacy files of the old cell layout (before 5.1), with what the reader's walk must follow before
# the cells: a FIELD section with a string array, and the points' METADATA (their cached L2 norm range)
when = vtkFloatArray()
when.SetName("TimeValue")
when.InsertNextValue(1.5)
label = vtkStringArray()
label.SetName("label")
label.InsertNextValue("scan 3")
pd.GetFieldData().AddArray(when)
pd.GetFieldData().AddArray(label)
pd.GetPoints().GetData().GetRange(-1)
emit("octahedron_ascii_v42.vtk", 1, vtkPolyDataWriter, lambda w: (w.SetFileTypeToASCII(), w.SetFileVersion(42)))
emit("octahedron_binary_v42.vtk", 1, vtkPolyDataWriter, lambda w: (w.SetFileTypeToBinary(), w.SetFileVersion(42)))
sys.exit(0)
