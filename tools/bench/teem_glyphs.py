#!/usr/bin/env python3
"""teem_glyphs.py — the glyphs of glyph_bench as a teem tensor volume, and the teem command.

    tools/bench/teem_glyphs.py [grid=64] [size=2048] [spp=4] [threads=2] [--dir /tmp/teem]

Writes DIR/glyphs.nhdr (+ .raw): a grid x grid x 1 volume of 3D-masked-symmetric-matrix
tensors (confidence, xx, xy, xz, yy, yz, zz) whose eigenvalues are glyph_bench's ellipsoid
radii and whose major eigenvector is its axis, one per grid cell at unit spacing; then prints
the `teem-tend glyph -rt` command (teem-apps, Debian's package) that ray-traces them as
ellipsoids ("sphere" glyphs scaled by the eigenvalues) from above with an orthographic camera
framing the grid, at size^2 pixels, spp samples and the given threads — the same glyphs,
pixels, samples and threads as `glyph_bench size grid spp threads`. Time both as whole
processes (e.g. /usr/bin/time -v, several runs, the median).
"""
import argparse
import math
import os
import struct


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("grid", nargs="?", type=int, default=64)
    ap.add_argument("size", nargs="?", type=int, default=2048)
    ap.add_argument("spp", nargs="?", type=int, default=4)
    ap.add_argument("threads", nargs="?", type=int, default=2)
    ap.add_argument("--dir", default="/tmp/teem")
    a = ap.parse_args()
    if a.grid < 1 or a.size < 1 or a.threads < 1 or math.isqrt(a.spp) ** 2 != a.spp:
        ap.error("grid, size and threads must be positive; teem needs a square spp")
    os.makedirs(a.dir, exist_ok=True)
    values = []
    g = a.grid
    for j in range(g):
        for i in range(g):
            # glyph_bench's glyph (i, j): angle, anisotropy and radii in units of the grid step.
            angle = 0.37 * i + 0.11 * j
            aniso = 0.3 + 0.7 * (i + j) / (2.0 * g)
            r0, r1, r2 = 0.45, 0.45 * aniso, 0.2
            c, s = math.cos(angle), math.sin(angle)
            xx = r0 * c * c + r1 * s * s
            xy = (r0 - r1) * c * s
            yy = r0 * s * s + r1 * c * c
            values += [1.0, xx, xy, 0.0, yy, 0.0, r2]
    with open(os.path.join(a.dir, "glyphs.raw"), "wb") as f:
        f.write(struct.pack("<%df" % len(values), *values))
    with open(os.path.join(a.dir, "glyphs.nhdr"), "w") as f:
        f.write(
            "NRRD0004\ntype: float\ndimension: 4\n"
            f"sizes: 7 {g} {g} 1\n"
            "kinds: 3D-masked-symmetric-matrix space space space\n"
            "space dimension: 3\nspace directions: none (1,0,0) (0,1,0) (0,0,1)\n"
            "space origin: (0,0,0)\nendian: little\nencoding: raw\ndata file: glyphs.raw\n")
    mid = 0.5 * (g - 1)
    half = 0.5 * g
    print(
        f"teem-tend glyph -rt -i {a.dir}/glyphs.nhdr -o {a.dir}/glyphs.nrrd -g sphere "
        f"-atr 0 -ctr 0 -a cl1 -fr {mid} {mid} 10 -at {mid} {mid} 0 -up 0 1 0 -or "
        f"-ur {-half} {half} -vr {-half} {half} -dn -5 -df 5 -is {a.size} {a.size} "
        f"-ns {a.spp} -nt {a.threads} -gsc 1 -adsp 0.2 0.8 0 30")


if __name__ == "__main__":
    main()
