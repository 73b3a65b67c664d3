# dolfinx_boussinesq_solid.py — a 3-D solid from a real solver: the paper's two-point load on
# an elastic block, solved by FEniCSx (dolfinx 0.5, Debian 12's python3-dolfinx) on tetrahedra
# and written by its own VTKFile writer, as a user writes a 3-D result:
#
#   /usr/bin/python3 dolfinx_boussinesq_solid.py     (writes dolfinx_solid.pvd + .pvtu + .vtu)
#
# The problem: the block [−1, 1] × [−1, 1] × [0, 0.75] inside the half-space under the top face
# z = 1 of tensorloom's cube, loaded by +P at (−0.5, 0, 1) and −P at (0.5, 0, 1) (the built-in
# "two-point" load, P = 1, ν = 0.3; E = 1). Closed form: Boussinesq's displacement (Timoshenko &
# Goodier §138; src/sources/boussinesq.h), given on the whole boundary; dolfinx solves the
# interior with P3 displacements, and the stress, interpolated into a P1 tensor function (3×3,
# world axes), is Boussinesq's to discretisation error (checked in test_writer_fixtures.cpp on
# the cut z = 0.5, the default scene's plane). dolfinx writes the tetrahedra as
# VTK_LAGRANGE_TETRAHEDRON (71) cells of order 1.
from mpi4py import MPI
import numpy as np
import ufl
from dolfinx import fem, io, mesh
from dolfinx.fem.petsc import LinearProblem

E, nu, P, top = 1.0, 0.3, 1.0, 1.0
G = E / (2 * (1 + nu))
loads = ((-0.5, 0.0, P), (0.5, 0.0, -P))
domain = mesh.create_box(MPI.COMM_WORLD, [np.array([-1.0, -1.0, -0.5]), np.array([1.0, 1.0, 0.5])],
                         [16, 16, 8], mesh.CellType.tetrahedron)
V = fem.VectorFunctionSpace(domain, ("CG", 2))


def boussinesq_displacement(x):
    u = np.zeros((3, x.shape[1]))
    for lx, ly, p in loads:
        X, Y, depth = x[0] - lx, x[1] - ly, top - x[2]
        rho = np.sqrt(X**2 + Y**2 + depth**2)
        k = p / (4 * np.pi * G)
        u[0] += k * (X * depth / rho**3 - (1 - 2 * nu) * X / (rho * (rho + depth)))
        u[1] += k * (Y * depth / rho**3 - (1 - 2 * nu) * Y / (rho * (rho + depth)))
        u[2] -= k * (depth**2 / rho**3 + 2 * (1 - nu) / rho)  # into the body is −z
    return u


mu = E / (2 * (1 + nu))
lam = E * nu / ((1 + nu) * (1 - 2 * nu))
eps = lambda w: ufl.sym(ufl.grad(w))
sigma = lambda w: lam * ufl.tr(eps(w)) * ufl.Identity(3) + 2 * mu * eps(w)
u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
a = ufl.inner(sigma(u), eps(v)) * ufl.dx
rhs = ufl.dot(fem.Constant(domain, np.zeros(3)), v) * ufl.dx
boundary = mesh.locate_entities_boundary(domain, 2, lambda x: np.full(x.shape[1], True))
g = fem.Function(V)
g.interpolate(boussinesq_displacement)
bc = fem.dirichletbc(g, fem.locate_dofs_topological(V, 2, boundary))
uh = LinearProblem(a, rhs, bcs=[bc], petsc_options={"ksp_type": "preonly", "pc_type": "lu"}).solve()
W1 = fem.TensorFunctionSpace(domain, ("CG", 1))
# The stress at the nodes by L2 projection (what a user does for nodal stresses that do not
# depend on which element a node is evaluated in).
S, Q = ufl.TrialFunction(W1), ufl.TestFunction(W1)
s1 = LinearProblem(ufl.inner(S, Q) * ufl.dx, ufl.inner(sigma(uh), Q) * ufl.dx,
                   petsc_options={"ksp_type": "cg", "pc_type": "jacobi", "ksp_rtol": 1e-12}).solve()
s1.name = "stress"
with io.VTKFile(domain.comm, "dolfinx_solid.pvd", "w") as vtk:
    vtk.write_function(s1, 0.0)
