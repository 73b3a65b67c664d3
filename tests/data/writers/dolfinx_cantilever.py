# dolfinx_cantilever.py — the stress of an end-loaded cantilever, solved and written by FEniCSx
# (dolfinx 0.5, Debian 12's python3-dolfinx) with its own writers, as a user writes them:
#
#   /usr/bin/python3 dolfinx_cantilever.py      (writes the files below, here)
#
#   dolfinx_p1.pvd (+ .pvtu, .vtu)  VTKFile, P1 point stress, two time steps (load P/2 at t = 0,
#                                   P at t = 1): dolfinx's VTK cells are VTK_LAGRANGE_TRIANGLE
#                                   (69) and its 2x2 tensor is padded to 9 values
#   dolfinx_p1.xdmf (+ .h5)         XDMFFile, the same P1 stress, both steps, node-centred
#   dolfinx_dg0.xdmf (+ .h5)        XDMFFile, the stress averaged per cell (DG0), cell-centred
#
# The problem (Timoshenko & Goodier §21): a beam 0 ≤ x ≤ L = 4, −c ≤ y ≤ c, c = 0.5, thickness
# 1, loaded by P at its free end x = 0, clamped at x = L; plane stress, E = 1000, ν = 0.3.
# Closed form (I = 2c³/3):
#     σxx = −P x y / I,   σyy = 0,   σxy = −P (c² − y²) / (2 I).
# Its displacement is a cubic, so P3 elements hold it exactly: the boundary is given that
# displacement and dolfinx solves the interior; the stress, interpolated into P1 (DG0) tensors,
# is then the closed form at the nodes (at the cell midpoints) up to the solver's rounding.
from mpi4py import MPI
import numpy as np
import ufl
from dolfinx import fem, io, mesh
from dolfinx.fem.petsc import LinearProblem

L, c, E, nu = 4.0, 0.5, 1000.0, 0.3
I = 2 * c**3 / 3
G = E / (2 * (1 + nu))
domain = mesh.create_rectangle(MPI.COMM_WORLD, [np.array([0.0, -c]), np.array([L, c])], [32, 8],
                               mesh.CellType.triangle)
V = fem.VectorFunctionSpace(domain, ("CG", 3))


def exact_displacement(P):
    def u(x):
        X, Y = x[0], x[1]
        ux = (-P * X**2 * Y / (2 * E * I) - nu * P * Y**3 / (6 * E * I) + P * Y**3 / (6 * I * G)
              + (P * L**2 / (2 * E * I) - P * c**2 / (2 * I * G)) * Y)
        uy = (nu * P * X * Y**2 / (2 * E * I) + P * X**3 / (6 * E * I) - P * L**2 * X / (2 * E * I)
              + P * L**3 / (3 * E * I))
        return np.vstack((ux, uy))
    return u


mu = E / (2 * (1 + nu))
lam = E * nu / (1 - nu**2)  # plane stress
eps = lambda w: ufl.sym(ufl.grad(w))
sigma = lambda w: lam * ufl.tr(eps(w)) * ufl.Identity(2) + 2 * mu * eps(w)
u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
a = ufl.inner(sigma(u), eps(v)) * ufl.dx
f = fem.Constant(domain, np.zeros(2))
rhs = ufl.dot(f, v) * ufl.dx
boundary = mesh.locate_entities_boundary(domain, 1, lambda x: np.full(x.shape[1], True))
dofs = fem.locate_dofs_topological(V, 1, boundary)

W1 = fem.TensorFunctionSpace(domain, ("CG", 1))
W0 = fem.TensorFunctionSpace(domain, ("DG", 0))
s1, s0 = fem.Function(W1, name="stress"), fem.Function(W0, name="stress")
with io.VTKFile(domain.comm, "dolfinx_p1.pvd", "w") as vtk, \
        io.XDMFFile(domain.comm, "dolfinx_p1.xdmf", "w") as x1, \
        io.XDMFFile(domain.comm, "dolfinx_dg0.xdmf", "w") as x0:
    x1.write_mesh(domain)
    x0.write_mesh(domain)
    for t, P in ((0.0, 0.5), (1.0, 1.0)):
        g = fem.Function(V)
        g.interpolate(exact_displacement(P))
        bc = fem.dirichletbc(g, dofs)
        uh = LinearProblem(a, rhs, bcs=[bc], petsc_options={"ksp_type": "preonly",
                                                            "pc_type": "lu"}).solve()
        s1.interpolate(fem.Expression(sigma(uh), W1.element.interpolation_points()))
        s0.interpolate(fem.Expression(sigma(uh), W0.element.interpolation_points()))
        vtk.write_function(s1, t)
        x1.write_function(s1, t)
        x0.write_function(s0, t)
