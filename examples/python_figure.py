"""A figure from an FEM-style field held in numpy: the plate with a hole under tension.

The stresses are Kirsch's closed form (a plate with a circular hole of radius a under a
uniaxial stress S along x), sampled at the nodes of a mesh of the annulus a ≤ r ≤ 4a as an FEM
code's nodal stresses would be; tensorloom draws the major stress trajectories as stripes over
the relative shear and writes a PNG and a PDF page with the colour bar and a scale bar.

    PYTHONPATH=build python3 examples/python_figure.py [OUT_DIR]

docs/python.md walks through it; CI runs it (ctest: example.python_figure).
"""
import os
import sys

import numpy as np

import tensorloom as tl

# -- the mesh: a polar grid of the annulus, each quad split in two triangles -------------------
a, S = 1.0, 1.0
radii = a * np.geomspace(1.0, 4.0, 33)  # finer at the hole, where the stress changes fastest
angles = np.linspace(0.0, 2 * np.pi, 192, endpoint=False)
R, T = np.meshgrid(radii, angles, indexing="ij")
points = np.column_stack([(R * np.cos(T)).ravel(), (R * np.sin(T)).ravel()])
nr, nt = len(radii), len(angles)
i, j = np.meshgrid(np.arange(nr - 1), np.arange(nt), indexing="ij")
p00 = (i * nt + j).ravel()
p01 = (i * nt + (j + 1) % nt).ravel()
p10, p11 = p00 + nt, p01 + nt
triangles = np.concatenate([np.column_stack([p00, p01, p11]), np.column_stack([p00, p11, p10])])

# -- the stresses: Kirsch (1898) in polar components, turned into x, y ------------------------
r, theta = R.ravel(), T.ravel()
q2, q4 = (a / r) ** 2, (a / r) ** 4
s_rr = S / 2 * (1 - q2) + S / 2 * (1 - 4 * q2 + 3 * q4) * np.cos(2 * theta)
s_tt = S / 2 * (1 + q2) - S / 2 * (1 + 3 * q4) * np.cos(2 * theta)
s_rt = -S / 2 * (1 + 2 * q2 - 3 * q4) * np.sin(2 * theta)
c, s = np.cos(theta), np.sin(theta)
stress = np.column_stack([
    s_rr * c * c + s_tt * s * s - 2 * s_rt * s * c,   # xx
    s_rr * s * s + s_tt * c * c + 2 * s_rt * s * c,   # yy
    (s_rr - s_tt) * s * c + s_rt * (c * c - s * s),   # xy
])

field = tl.Field(points, triangles, stress, unit="MPa")
# Kirsch's stress concentration: 3 S at the hole's top and bottom, the field's largest λ1.
assert abs(field.eigenvalues[:, 0].max() - 3 * S) < 1e-9, field.eigenvalues[:, 0].max()
print(field, f"λ_ref {field.lambda_ref:.3f} MPa")

# -- the scene: a dict with the JSON's keys ------------------------------------------------------
scene = {
    "title": "Plate with a hole under tension (Kirsch)",
    "film": {"width": 768, "spp": 4, "background": [1, 1, 1, 1], "dpi": 300},
    "camera": {"margin": 0.04},
    "layers": [
        # τ_R (Eq. 1) beneath: blue where the stress is near isotropic, red where most sheared.
        {"type": "color", "scalar": "tauR", "map": "blue-red", "range": "auto"},
        # The major trajectories as stripes whose spacing follows the minor stress (Eq. 5).
        {"preset": "stripe-major", "period_px": 8, "line_width": 0.4, "frequency": "eigenvalue",
         "background": [0, 0, 0, 0], "opacity": 0.85},
    ],
    "annotations": {"placement": "margin-bottom", "font_pt": 8},
}
image = tl.render(scene, field)
print(image, "rgba", image.rgba.shape, "tauR at the centre row:",
      np.nanmax(image.channels["tauR"][image.rgba.shape[0] // 2]))

out = sys.argv[1] if len(sys.argv) > 1 else "."
image.write(os.path.join(out, "kirsch.png"), os.path.join(out, "kirsch.pdf"))
print("wrote", os.path.join(out, "kirsch.png"), "and", os.path.join(out, "kirsch.pdf"))
