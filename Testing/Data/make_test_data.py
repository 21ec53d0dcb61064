#!/usr/bin/env python3
"""Writes the small test meshes of Testing/Data (run with Debian's /usr/bin/python3, VTK modules).

The files are committed; this script documents how they were made and can remake them.
  sphere_uv.vtp       closed genus 0, UV sphere: needle triangles at the poles (min angle ~7 deg)
  hemisphere.vtp      open surface with one boundary loop, UV parametrised (slivers at the pole)
  genus2.vtp          closed genus 2, marching cubes of an implicit double torus (CAD-like slivers,
                      near-degenerate faces)
  cylinder_cad.vtp    closed capped cylinder as a CAD exporter writes it: long side slivers and
                      48-gon caps triangulated as fans
  spot.ply            Keenan Crane's "spot" (public domain), a real scanned-style mesh (copied as is)
"""
import math
import sys
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData, vtkImageData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter, vtkFlyingEdges3D, vtkPolyDataNormals
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkCommonCore import vtkFloatArray


def write(pd, name):
    w = vtkXMLPolyDataWriter()
    w.SetFileName(name)
    w.SetInputData(pd)
    w.SetDataModeToBinary()
    w.Write()
    print(name, pd.GetNumberOfPoints(), "points", pd.GetNumberOfCells(), "cells")


def clean(pd):
    c = vtkCleanPolyData()
    c.SetInputData(pd)
    c.Update()
    t = vtkTriangleFilter()
    t.SetInputConnection(c.GetOutputPort())
    t.Update()
    out = vtkPolyData()
    out.SetPoints(t.GetOutput().GetPoints())
    out.SetPolys(t.GetOutput().GetPolys())
    return out


def sphere(theta, phi, end_phi=180.0):
    s = vtkSphereSource()
    s.SetThetaResolution(theta)
    s.SetPhiResolution(phi)
    s.SetEndPhi(end_phi)
    s.SetRadius(1.0)
    s.Update()
    return clean(s.GetOutput())


def genus2(n=36):
    img = vtkImageData()
    img.SetDimensions(2 * n, n, n // 2 + 4)
    sx, sy, sz = 4.4 / (2 * n - 1), 2.2 / (n - 1), 1.2 / (n // 2 + 3)
    img.SetOrigin(-2.2, -1.1, -0.6)
    img.SetSpacing(sx, sy, sz)
    vals = vtkFloatArray()
    vals.SetName("f")
    dims = img.GetDimensions()
    for k in range(dims[2]):
        z = -0.6 + k * sz
        for j in range(dims[1]):
            y = -1.1 + j * sy
            for i in range(dims[0]):
                x = -2.2 + i * sx
                # a thickened band around the lemniscate of Bernoulli (a*b = 1): a disc with two holes
                a = ((x - 1.0) ** 2 + y * y)
                b = ((x + 1.0) ** 2 + y * y)
                f = (a * b - 1.0) ** 2 * 0.25 + z * z - 0.04
                vals.InsertNextValue(f)
    img.GetPointData().SetScalars(vals)
    fe = vtkFlyingEdges3D()
    fe.SetInputData(img)
    fe.SetValue(0, 0.0)
    fe.ComputeNormalsOff()
    fe.ComputeGradientsOff()
    fe.ComputeScalarsOff()
    fe.Update()
    return clean(fe.GetOutput())


def cylinder_cad(res=48, height=3.0, radius=0.5):
    pts = vtkPoints()
    polys = vtkCellArray()
    for z in (0.0, height):
        for i in range(res):
            a = 2 * math.pi * i / res
            pts.InsertNextPoint(radius * math.cos(a), radius * math.sin(a), z)
    for i in range(res):
        j = (i + 1) % res
        # one long rectangle per facet, split into two slivers, as STL exporters do
        polys.InsertNextCell(3, [i, j, res + j])
        polys.InsertNextCell(3, [i, res + j, res + i])
    polys.InsertNextCell(res, list(reversed(range(res))))  # bottom cap, outward normal -z
    polys.InsertNextCell(res, [res + i for i in range(res)])  # top cap
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(polys)
    t = vtkTriangleFilter()
    t.SetInputData(pd)
    t.Update()
    out = vtkPolyData()
    out.SetPoints(t.GetOutput().GetPoints())
    out.SetPolys(t.GetOutput().GetPolys())
    return out


if __name__ == "__main__":
    write(sphere(24, 13), "sphere_uv.vtp")
    write(sphere(24, 9, 90.0), "hemisphere.vtp")
    write(genus2(), "genus2.vtp")
    write(cylinder_cad(), "cylinder_cad.vtp")
