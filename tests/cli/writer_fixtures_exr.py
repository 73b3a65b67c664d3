#!/usr/bin/env python3
"""Each real writer's file (tests/data/writers/) renders with nothing but its name, and the
EXR's lambda1 and lambda2 agree with the problem's closed form within 1 % (of the largest
principal stress) at every pixel wholly inside the domain (issue 30).

    writer_fixtures_exr.py TENSORLOOM WRITERS_DIR

Each pixel's value is the mean of its samples, so the closed form is averaged over a 4 × 4
grid in the pixel; the pixel centre goes to world coordinates by the EXR's worldToNDC. The
error left is the mesh's: linear interpolation between the nodes (the FEM's own error at the
nodes is checked in tests/sources/test_writer_fixtures.cpp). Only the standard library and
oiiotool (openimageio-tools) are used.
"""
import json
import math
import os
import subprocess
import sys

T, DIR = sys.argv[1], sys.argv[2]


def eig(xx, xy, yy):
    m, d = 0.5 * (xx + yy), math.hypot(0.5 * (xx - yy), xy)
    return m + d, m - d


def cantilever(x, y, load=1.0):
    c = 0.5
    inertia = 2 * c**3 / 3
    return -load * x * y / inertia, -load * (c * c - y * y) / (2 * inertia), 0.0


def lame(x, y, pressure=1.0):
    r2 = x * x + y * y
    r = math.sqrt(r2)
    srr, stt = pressure / 3 * (1 - 4 / r2), pressure / 3 * (1 + 4 / r2)
    c, s = x / r, y / r
    return srr * c * c + stt * s * s, (srr - stt) * s * c, srr * s * s + stt * c * c


def annulus(x, y, margin):
    return 1 + margin < math.hypot(x, y) < 2 - margin


def cut_stress(frame):
    o, e1, e2 = frame["origin"], frame["e1"], frame["e2"]

    def stress(u, v):
        X = [o[k] + u * e1[k] + v * e2[k] for k in range(3)]
        s = [[3 * X[1] - 2 * X[2] + 1, 0.5, -0.25], [0.5, 0, 0], [-0.25, 0, 0]]
        e = (e1, e2)
        r = [[sum(e[a][i] * s[i][j] * e[b][j] for i in range(3) for j in range(3))
              for b in range(2)] for a in range(2)]
        return r[0][0], r[0][1], r[1][1]
    return stress


def world_to_ndc(exr):
    info = subprocess.run(["oiiotool", "--info", "-v", exr], capture_output=True, text=True,
                          check=True).stdout
    line = next(l for l in info.splitlines() if "worldToNDC" in l)
    return [float(v) for v in line.split(":", 1)[1].split(",")]


def pixels(exr):
    # EXR keeps channels sorted by name: A, lambda1, lambda2 is the order that comes back.
    subprocess.run(["oiiotool", exr, "--ch", "A,lambda1,lambda2", "-o", exr + ".l.exr"], check=True)
    out = subprocess.run(["oiiotool", "--dumpdata", exr + ".l.exr"], capture_output=True,
                         text=True, check=True).stdout
    os.remove(exr + ".l.exr")
    for line in out.splitlines()[1:]:
        where, values = line.split(":")
        px, py = (int(v) for v in where.strip()[len("Pixel ("):-1].split(","))
        yield px, py, [float(v) for v in values.split()]


def check(name, stress, inside, size="256x256"):
    stem = os.path.splitext(name)[0]
    subprocess.run([T, "render", os.path.join(DIR, name), "--size", size, "--no-cache", "-q",
                    "-o", stem + ".exr"], check=True)
    m = world_to_ndc(stem + ".exr")
    w, h = (int(v) for v in size.split("x"))
    worst, largest, count, where = 0.0, 0.0, 0, None
    for px, py, (alpha, l1, l2) in pixels(stem + ".exr"):
        if alpha < 1:
            continue
        sub = [((px + (i + 0.5) / 4) / w, (py + (j + 0.5) / 4) / h) for i in range(4) for j in range(4)]
        world = [((nx - m[12]) / m[0], (ny - m[13]) / m[5]) for nx, ny in sub]
        if not all(inside(x, y) for x, y in world):
            continue
        exact = [eig(*stress(x, y)) for x, y in world]
        e1 = sum(e[0] for e in exact) / len(exact)
        e2 = sum(e[1] for e in exact) / len(exact)
        largest = max(largest, abs(e1), abs(e2))
        if max(abs(l1 - e1), abs(l2 - e2)) > worst:
            worst, where = max(abs(l1 - e1), abs(l2 - e2)), world[0]
        count += 1
    ratio = worst / largest if largest else float("inf")
    print(f"{name}: {count} pixels inside, worst |lambda - closed form| = {100 * ratio:.3f} % "
          f"of the largest {largest:.4g}, at {where}")
    if count < 100 or ratio > 0.01:
        sys.exit(f"{name}: the EXR does not agree with the closed form within 1 %")


frame = json.loads(subprocess.run([T, "info", "--json", os.path.join(DIR, "vtk_cut_slice.vtp")],
                                  capture_output=True, text=True, check=True).stdout)["plane"]
box = lambda x, y: 0.02 < x < 3.98 and abs(y) < 0.49
check("dolfinx_p1.pvd", cantilever, box, "512x128")
check("dolfinx_p1.xdmf", cantilever, box, "512x128")
check("dolfinx_dg0.xdmf", cantilever, box, "512x128")
check("freefem_lame.vtu", lame, lambda x, y: annulus(x, y, 0.02))
check("meshio_lame.xdmf", lame, lambda x, y: annulus(x, y, 0.02))
check("meshio_lame.exo", lame, lambda x, y: annulus(x, y, 0.02))
check("vtk_lame.exo", lame, lambda x, y: annulus(x, y, 0.02))
# The slice of the box: inside the box, away from its faces (the plane's own coordinates).
check("vtk_cut_slice.vtp", cut_stress(frame), lambda u, v: True)
print("writer-fixtures-exr")
