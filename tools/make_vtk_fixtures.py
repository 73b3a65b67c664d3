#!/usr/bin/python3
"""Writes the small VTK fixtures under tests/data/vtk/ with real VTK (Debian's python3-vtk9).

Run once, after `tools/setup.sh --fixtures`:   /usr/bin/python3 tools/make_vtk_fixtures.py
CI never runs this: the outputs are committed.

The data: VTK's vtkPointLoad (Boussinesq, load 1, nu 0.3, model bounds [-1,1]^3, 9^3
samples), a horizontal slice at the grid nodes z = 0.5 (so the tensors are the exact analytic
values, stored as float32), triangulated. The same slice is saved in every format the readers
support, plus variants: a vertical slice (y = 0.25), an oblique copy (points and tensors
rotated together), and a zlib file with several blocks.
"""
import math
import os
import sys

import vtk
from vtk.util import numpy_support as ns
import numpy as np

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "data", "vtk")


def point_load(dims=9):
    src = vtk.vtkPointLoad()
    src.SetLoadValue(1.0)
    src.SetPoissonsRatio(0.3)
    src.SetModelBounds(-1, 1, -1, 1, -1, 1)
    src.SetSampleDimensions(dims, dims, dims)
    src.ComputeEffectiveStressOff()
    src.Update()
    return src.GetOutput()


def slice_voi(image, voi):
    ex = vtk.vtkExtractVOI()
    ex.SetInputData(image)
    ex.SetVOI(*voi)
    ex.Update()
    tri = vtk.vtkDataSetTriangleFilter()
    tri.SetInputConnection(ex.GetOutputPort())
    tri.Update()
    grid = tri.GetOutput()  # vtkUnstructuredGrid of VTK_TRIANGLE cells
    grid.GetPointData().SetActiveTensors("PointLoadTensors")
    return grid


def slice_voi_surface(image, voi):
    """A slice as triangulated polydata (vtkDataSetTriangleFilter skips x-z slices)."""
    ex = vtk.vtkExtractVOI()
    ex.SetInputData(image)
    ex.SetVOI(*voi)
    geo = vtk.vtkImageDataGeometryFilter()
    geo.SetInputConnection(ex.GetOutputPort())
    tri = vtk.vtkTriangleFilter()
    tri.SetInputConnection(geo.GetOutputPort())
    tri.Update()
    poly = tri.GetOutput()
    poly.GetPointData().SetActiveTensors("PointLoadTensors")
    assert poly.GetNumberOfPolys() > 0
    return poly


def to_polydata(grid):
    geo = vtk.vtkGeometryFilter()
    geo.SetInputData(grid)
    geo.Update()
    poly = geo.GetOutput()
    poly.GetPointData().SetActiveTensors("PointLoadTensors")
    return poly


def write_legacy(data, name, binary, version):
    w = vtk.vtkPolyDataWriter() if data.IsA("vtkPolyData") else vtk.vtkUnstructuredGridWriter()
    w.SetInputData(data)
    w.SetFileName(os.path.join(OUT, name))
    if binary:
        w.SetFileTypeToBinary()
    else:
        w.SetFileTypeToASCII()
    w.SetFileVersion(version)
    assert w.Write() == 1, name


def write_vtu(grid, name, mode, encode=True, compress=False, header64=False, block_size=None):
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetInputData(grid)
    w.SetFileName(os.path.join(OUT, name))
    {"ascii": w.SetDataModeToAscii, "binary": w.SetDataModeToBinary,
     "appended": w.SetDataModeToAppended}[mode]()
    w.SetEncodeAppendedData(1 if encode else 0)
    if compress:
        w.SetCompressorTypeToZLib()
        if block_size:
            w.SetBlockSize(block_size)
    else:
        w.SetCompressorTypeToNone()
    if header64:
        w.SetHeaderTypeToUInt64()
    else:
        w.SetHeaderTypeToUInt32()
    assert w.Write() == 1, name


def rotated(grid):
    """A copy with points and tensors rotated by the same rotation (an oblique plane)."""
    a, b = math.radians(30), math.radians(40)
    rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    rz = np.array([[math.cos(b), -math.sin(b), 0], [math.sin(b), math.cos(b), 0], [0, 0, 1]])
    r = rz @ rx
    out = vtk.vtkUnstructuredGrid()
    out.DeepCopy(grid)
    pts = ns.vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
    out.GetPoints().SetData(ns.numpy_to_vtk(pts @ r.T, deep=1))
    t = ns.vtk_to_numpy(grid.GetPointData().GetArray("PointLoadTensors")).astype(np.float64).reshape(-1, 3, 3)
    rt = np.einsum("ij,njk,lk->nil", r, t, r).reshape(-1, 9)
    arr = ns.numpy_to_vtk(rt, deep=1)
    arr.SetName("PointLoadTensors")
    out.GetPointData().RemoveArray("PointLoadTensors")
    out.GetPointData().AddArray(arr)
    out.GetPointData().SetActiveTensors("PointLoadTensors")
    return out


def main():
    os.makedirs(OUT, exist_ok=True)
    image = point_load()
    z_slice = slice_voi(image, (0, 8, 0, 8, 6, 6))  # z = 0.5
    y_slice = slice_voi_surface(image, (0, 8, 5, 5, 0, 8))  # y = 0.25
    poly = to_polydata(z_slice)

    write_legacy(poly, "poly_ascii_42.vtk", False, 42)
    write_legacy(poly, "poly_binary_42.vtk", True, 42)
    write_legacy(poly, "poly_ascii_51.vtk", False, 51)
    write_legacy(poly, "poly_binary_51.vtk", True, 51)
    write_legacy(z_slice, "ugrid_ascii_42.vtk", False, 42)
    write_legacy(z_slice, "ugrid_binary_42.vtk", True, 42)
    write_legacy(z_slice, "ugrid_ascii_51.vtk", False, 51)
    write_legacy(z_slice, "ugrid_binary_51.vtk", True, 51)
    write_legacy(y_slice, "yslice_ascii_51.vtk", False, 51)

    write_vtu(z_slice, "ascii.vtu", "ascii")
    write_vtu(z_slice, "binary.vtu", "binary")
    write_vtu(z_slice, "binary_uint64.vtu", "binary", header64=True)
    write_vtu(z_slice, "appended_raw.vtu", "appended", encode=False)
    write_vtu(z_slice, "appended_base64.vtu", "appended", encode=True)
    write_vtu(z_slice, "zlib_binary.vtu", "binary", compress=True)
    write_vtu(z_slice, "zlib_appended_raw_uint64.vtu", "appended", encode=False, compress=True,
              header64=True, block_size=512)  # several blocks per array
    write_vtu(z_slice, "zlib_appended_base64.vtu", "appended", encode=True, compress=True)
    write_vtu(rotated(z_slice), "oblique.vtu", "binary")

    # The analytic comparison needs VTK's conventions: report them for the test's header.
    p = z_slice.GetPoints().GetPoint(0)
    t = z_slice.GetPointData().GetArray("PointLoadTensors").GetTuple9(0)
    print("wrote fixtures to", os.path.normpath(OUT))
    print("point 0", p, "tensor", t)


if __name__ == "__main__":
    sys.exit(main())
