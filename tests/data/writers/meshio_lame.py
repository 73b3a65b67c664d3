# meshio_lame.py — the Lamé cylinder's exact stress on a mesh of the annulus, written by meshio
# 7.0 (Debian 12's python3-meshio) in two of its formats, as codes that use meshio write them:
#
#   /usr/bin/python3 meshio_lame.py      (writes the files below, here)
#
#   meshio_lame.xdmf (+ .h5)  meshio's XDMF TimeSeriesWriter: a Temporal collection of two steps
#                             (pressure 0.5 at t = 0, 1 at t = 1), the mesh by xi:include with a
#                             `//Grid[@Name=...]` xpointer, the stress a point "Matrix" of 2×2
#   meshio_lame.exo           meshio's Exodus II writer (netCDF-4): the stress as three nodal
#                             variables stress_xx, stress_yy, stress_xy, as Exodus codes keep it
#   meshio_lame.vtu           meshio's VTU writer: the stress one point array (xx, yy, xy)
#
# The annulus 1 ≤ r ≤ 2 as a polar grid (9 radii × 72 angles) of triangles; at each node the
# closed form for a thick cylinder under internal pressure p, outer wall free (Lamé):
#     σrr = p/3 (1 − 4/r²),   σθθ = p/3 (1 + 4/r²),   σrθ = 0
# rotated into x, y. Exact at the nodes, linear between them.
import meshio
import numpy as np

nr, nt = 9, 72
r = np.linspace(1.0, 2.0, nr)
t = np.linspace(0.0, 2 * np.pi, nt, endpoint=False)
R, T = np.meshgrid(r, t, indexing="ij")
points = np.column_stack([(R * np.cos(T)).ravel(), (R * np.sin(T)).ravel()])
triangles = []
for i in range(nr - 1):
    for j in range(nt):
        a, b = i * nt + j, i * nt + (j + 1) % nt
        c, d = a + nt, b + nt
        triangles += [[a, b, d], [a, d, c]]
triangles = np.array(triangles)


def stress(p):
    rr = np.hypot(points[:, 0], points[:, 1])
    c, s = points[:, 0] / rr, points[:, 1] / rr
    srr, stt = p / 3 * (1 - 4 / rr**2), p / 3 * (1 + 4 / rr**2)
    return srr * c * c + stt * s * s, srr * s * s + stt * c * c, (srr - stt) * s * c


with meshio.xdmf.TimeSeriesWriter("meshio_lame.xdmf") as writer:
    writer.write_points_cells(points, [("triangle", triangles)])
    for time, p in ((0.0, 0.5), (1.0, 1.0)):
        xx, yy, xy = stress(p)
        writer.write_data(time, point_data={"stress": np.stack(
            [np.column_stack([xx, xy]), np.column_stack([xy, yy])], axis=1)})

xx, yy, xy = stress(1.0)
meshio.write("meshio_lame.exo", meshio.Mesh(
    np.column_stack([points, np.zeros(len(points))]), [("triangle", triangles)],
    point_data={"stress_xx": xx, "stress_yy": yy, "stress_xy": xy}))

# meshio_lame.vtu: meshio's VTU writer, the stress at p = 1 as one point array of three
# components (xx, yy, xy), as 2-D codes that use meshio write it (the Python module's tests
# build the same field from numpy arrays and compare).
meshio.write("meshio_lame.vtu", meshio.Mesh(
    np.column_stack([points, np.zeros(len(points))]), [("triangle", triangles)],
    point_data={"stress": np.column_stack([xx, yy, xy])}))
