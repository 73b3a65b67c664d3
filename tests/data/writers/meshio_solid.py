# meshio_solid.py — a mixed 3-D solid (hexahedra beside tetrahedra) with an exact linear stress,
# written by meshio 7.0 (Debian 12's python3-meshio) in two of its formats, as codes that use
# meshio write solids:
#
#   /usr/bin/python3 meshio_solid.py      (writes the files below, here)
#
#   meshio_solid.xdmf (+ .h5)  meshio's XDMF writer: two cell blocks, so one "Mixed" topology
#                              (XDMF ids 9 hexahedron, 6 tetrahedron); the stress a point
#                              "Matrix" of 3×3
#   meshio_solid.exo           meshio's Exodus II writer (netCDF-4): a HEX8 and a TETRA4 block,
#                              the stress as six nodal variables stress_xx … stress_xz
#   meshio_pieces.vtu          meshio's VTU writer: two separate blocks of hexahedra, the first
#                              with a square hole through it (a plate with a hole beside a
#                              second part), any cut of them two pieces and a hole
#
# The unit cube as 4³ small cubes: hexahedra where x < 0.5, beyond it six tetrahedra each
# (Freudenthal), so the interface's square faces are whole on one side and split by a diagonal
# on the other. At each node a linear stress in equilibrium with no body force,
#     σxx = 1 + y,  σyy = 0.5 − x,  σzz = 0.2 x + 0.3 y,  σxy = 0.25,  σyz = 0.1,  σxz = −0.4
# so any plane cut of the solid is exact, and its in-plane part is Eᵀ·σ·E of that.
import itertools
import meshio
import numpy as np

n = 4
idx = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i
points = np.array([[i / n, j / n, k / n] for k in range(n + 1) for j in range(n + 1)
                   for i in range(n + 1)])
hexahedra, tetrahedra = [], []
for k, j, i in itertools.product(range(n), repeat=3):
    if i < n // 2:
        hexahedra.append([idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
                          idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1),
                          idx(i, j + 1, k + 1)])
        continue
    for order in itertools.permutations(range(3)):
        c = [i, j, k]
        tet = [idx(*c)]
        for axis in order:
            c[axis] += 1
            tet.append(idx(*c))
        tetrahedra.append(tet)
x, y, z = points.T
xx, yy, zz = 1 + y, 0.5 - x, 0.2 * x + 0.3 * y
xy, yz, xz = np.full_like(x, 0.25), np.full_like(x, 0.1), np.full_like(x, -0.4)
matrix = np.stack([np.column_stack([xx, xy, xz]), np.column_stack([xy, yy, yz]),
                   np.column_stack([xz, yz, zz])], axis=1)
cells = [("hexahedron", np.array(hexahedra)), ("tetra", np.array(tetrahedra))]
meshio.write("meshio_solid.xdmf", meshio.Mesh(points, cells, point_data={"stress": matrix}))
meshio.write("meshio_solid.exo", meshio.Mesh(points, cells, point_data={
    "stress_xx": xx, "stress_yy": yy, "stress_zz": zz, "stress_xy": xy, "stress_yz": yz,
    "stress_xz": xz}))

# Two blocks of 4 × 4 × 2 hexahedra of side 0.25, [0, 1] and [1.5, 2.5] in x, the first without
# its middle 2 × 2 columns; the same linear stress.
pieces, hexes = [], []
for x0, hole in ((0.0, True), (1.5, False)):
    first = len(pieces)
    at = lambda i, j, k: first + (k * 5 + j) * 5 + i
    pieces += [[x0 + i / 4, j / 4, k / 4] for k in range(3) for j in range(5) for i in range(5)]
    for k, j, i in itertools.product(range(2), range(4), range(4)):
        if hole and 1 <= i < 3 and 1 <= j < 3:
            continue
        hexes.append([at(i, j, k), at(i + 1, j, k), at(i + 1, j + 1, k), at(i, j + 1, k),
                      at(i, j, k + 1), at(i + 1, j, k + 1), at(i + 1, j + 1, k + 1),
                      at(i, j + 1, k + 1)])
pieces = np.array(pieces)
x, y, z = pieces.T
xx, yy, zz = 1 + y, 0.5 - x, 0.2 * x + 0.3 * y
xy, yz, xz = np.full_like(x, 0.25), np.full_like(x, 0.1), np.full_like(x, -0.4)
matrix = np.stack([np.column_stack([xx, xy, xz]), np.column_stack([xy, yy, yz]),
                   np.column_stack([xz, yz, zz])], axis=1)
meshio.write("meshio_pieces.vtu", meshio.Mesh(pieces, [("hexahedron", np.array(hexes))],
                                              point_data={"stress": matrix.reshape(-1, 9)}))
