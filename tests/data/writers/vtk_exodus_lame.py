# vtk_exodus_lame.py — the Lamé cylinder's exact stress per cell, written by VTK's Exodus II
# writer (vtkExodusIIWriter, VTK 9.1, Debian 12's python3-vtk9, with VTK's own Exodus
# library), as a VTK-based code or a ParaView user saves a result to Exodus:
#
#   /usr/bin/python3 vtk_exodus_lame.py      (writes vtk_lame.exo here)
#
# The annulus 1 ≤ r ≤ 2 as a polar grid of triangles (17 radii × 72 angles); each triangle
# carries the closed form at its centroid (internal pressure 1, outer wall free):
#     σrr = (1 − 4/r²)/3,   σθθ = (1 + 4/r²)/3
# as three element variables sigma_xx, sigma_yy, sigma_xy, as Exodus keeps components.
import numpy as np
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid, VTK_TRIANGLE
from vtkmodules.vtkCommonCore import vtkPoints, vtkIdList
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkIOExodus import vtkExodusIIWriter
nr, nt = 17, 72
r = np.linspace(1.0, 2.0, nr); t = np.linspace(0, 2*np.pi, nt, endpoint=False)
R, T = np.meshgrid(r, t, indexing="ij")
P = np.column_stack([(R*np.cos(T)).ravel(), (R*np.sin(T)).ravel(), np.zeros(R.size)])
g = vtkUnstructuredGrid(); pts = vtkPoints(); pts.SetData(numpy_to_vtk(P, deep=True)); g.SetPoints(pts)
tris=[]
for i in range(nr-1):
    for j in range(nt):
        a,b=i*nt+j,i*nt+(j+1)%nt; c,d=a+nt,b+nt; tris += [[a,b,d],[a,d,c]]
for tr in tris:
    ids=vtkIdList(); [ids.InsertNextId(k) for k in tr]; g.InsertNextCell(VTK_TRIANGLE, ids)
C = np.array([P[tr].mean(0) for tr in tris])
def lame(X):
    rr=np.hypot(X[:,0],X[:,1]); c,s=X[:,0]/rr,X[:,1]/rr; srr,stt=(1-4/rr**2)/3,(1+4/rr**2)/3
    return srr*c*c+stt*s*s, srr*s*s+stt*c*c, (srr-stt)*s*c
for name, v in zip(["sigma_xx","sigma_yy","sigma_xy"], lame(C)):
    a=numpy_to_vtk(v, deep=True); a.SetName(name); g.GetCellData().AddArray(a)
w=vtkExodusIIWriter(); w.SetInputData(g); w.SetFileName("vtk_lame.exo"); w.WriteAllTimeStepsOff(); w.Write()
