# vtk_cut_slice.py — a planar slice of a 3-D solid, cut by VTK's own cutter (vtkCutter, VTK 9.1,
# Debian 12's python3-vtk9) as ParaView's Slice filter cuts it, and saved as VTK saves a cut:
#
#   /usr/bin/python3 vtk_cut_slice.py      (writes the files below, here)
#
#   vtk_cut_slice.vtp            the cut as PolyData (XML), as it comes out of the cutter: every
#                                triangle with its own three points, and degenerate triangles
#                                (two of their points at one place) wherever the plane passes
#                                through a mesh vertex: 98 of 276 here
#   vtk_cut_solid.vtu            the solid itself (tetrahedra and their stress), as VTK writes
#                                it: tensorloom's own cut (--cut) is held to VTK's
#   vtk_cut_slice.expected.json  what VTK measures on that slice: its area, its triangles and
#                                slivers, the in-plane principal stresses' ranges
#
# The solid: the box [0, 2] × [0, 1] × [0, 1], a 9 × 5 × 5 grid of points cut into tetrahedra
# (vtkDataSetTriangleFilter). Its stress, a closed form in equilibrium with no body force —
# a beam bent about two axes with constant shear flows:
#     σxx = 3 y − 2 z + 1,  σxy = 0.5,  σxz = −0.25,  σyy = σzz = σyz = 0
# — is linear in the coordinates, so the cutter's interpolation along tetrahedron edges is
# exact. The oblique plane x + 2y + 3z = 3.5 (normal (1, 2, 3)/√14) passes through grid points.
import json
import math

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPlane
from vtkmodules.vtkFiltersCore import vtkCutter
from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter
from vtkmodules.vtkFiltersVerdict import vtkCellQuality
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter


def stress(p):
    x, y, z = p
    return np.array([[3 * y - 2 * z + 1, 0.5, -0.25], [0.5, 0, 0], [-0.25, 0, 0]])


box = vtkImageData()
box.SetDimensions(9, 5, 5)
box.SetSpacing(0.25, 0.25, 0.25)
tets = vtkDataSetTriangleFilter()
tets.SetInputData(box)
tets.Update()
solid = tets.GetOutput()
points = vtk_to_numpy(solid.GetPoints().GetData())
sigma = numpy_to_vtk(np.array([stress(p).ravel() for p in points]), deep=True)
sigma.SetName("stress")
solid.GetPointData().SetTensors(sigma)

solid_writer = vtkXMLUnstructuredGridWriter()
solid_writer.SetInputData(solid)
solid_writer.SetFileName("vtk_cut_solid.vtu")
solid_writer.Write()

plane = vtkPlane()
plane.SetOrigin(1, 0.5, 0.5)
plane.SetNormal(*(np.array([1.0, 2, 3]) / math.sqrt(14)))
cutter = vtkCutter()
cutter.SetInputData(solid)
cutter.SetCutFunction(plane)
cutter.Update()
cut = cutter.GetOutput()
writer = vtkXMLPolyDataWriter()
writer.SetInputData(cut)
writer.SetFileName("vtk_cut_slice.vtp")
writer.SetDataModeToAscii()
writer.Write()

# What VTK sees on the cut: areas by vtkCellQuality, principal stresses in the plane.
quality = vtkCellQuality()
quality.SetInputData(cut)
quality.SetQualityMeasureToArea()
quality.Update()
areas = vtk_to_numpy(quality.GetOutput().GetCellData().GetArray("CellQuality"))
n = np.array([1.0, 2, 3]) / math.sqrt(14)
e1 = np.array([1.0, 0, 0]) - n[0] * n; e1 /= np.linalg.norm(e1)
e2 = np.cross(n, e1)
E = np.stack([e1, e2], axis=1)
lams = []
cut_points = vtk_to_numpy(cut.GetPoints().GetData())
cut_sigma = vtk_to_numpy(cut.GetPointData().GetArray("stress")).reshape(-1, 3, 3)
for s in cut_sigma:
    lams.append(np.linalg.eigvalsh(E.T @ s @ E))  # ascending: λ2, λ1
lams = np.array(lams)
lengths = [max(np.linalg.norm(cut_points[c[i]] - cut_points[c[(i + 1) % 3]]) for i in range(3))
           for c in (vtk_to_numpy(cut.GetPolys().GetConnectivityArray()).reshape(-1, 3),)[0]]
expected = {
    "points": int(cut.GetNumberOfPoints()),
    "triangles": int(cut.GetNumberOfCells()),
    "degenerate": int(np.sum(areas <= 1e-9 * np.array(lengths) ** 2)),
    "area": float(np.sum(areas)),
    "lambda1": [float(lams[:, 1].min()), float(lams[:, 1].max())],
    "lambda2": [float(lams[:, 0].min()), float(lams[:, 0].max())],
}
with open("vtk_cut_slice.expected.json", "w") as f:
    json.dump(expected, f, indent=1)
print(expected)
