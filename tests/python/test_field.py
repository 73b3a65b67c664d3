"""tensorloom.Field: from numpy arrays, from meshio, from files and built in — against the
closed form of the Lamé cylinder (tests/data/writers/meshio_lame.vtu, written by meshio) and
against each other."""
import numpy as np
import pytest

LAME = "tests/data/writers/meshio_lame.vtu"


def lame_arrays():
    """The annulus and stress meshio_lame.py wrote (p = 1), made again here from the closed
    form: σrr = p/3 (1 − 4/r²), σθθ = p/3 (1 + 4/r²), σrθ = 0."""
    nr, nt = 9, 72
    r = np.linspace(1.0, 2.0, nr)
    t = np.linspace(0.0, 2 * np.pi, nt, endpoint=False)
    R, T = np.meshgrid(r, t, indexing="ij")
    points = np.column_stack([(R * np.cos(T)).ravel(), (R * np.sin(T)).ravel()])
    tri = []
    for i in range(nr - 1):
        for j in range(nt):
            a, b = i * nt + j, i * nt + (j + 1) % nt
            tri += [[a, b, b + nt], [a, b + nt, a + nt]]
    rr = np.hypot(points[:, 0], points[:, 1])
    c, s = points[:, 0] / rr, points[:, 1] / rr
    p = 1.0  # in the script's own order of operations, so the bits agree
    srr, stt = p / 3 * (1 - 4 / rr**2), p / 3 * (1 + 4 / rr**2)
    xx, yy, xy = srr * c * c + stt * s * s, srr * s * s + stt * c * c, (srr - stt) * s * c
    return points, np.array(tri), np.column_stack([xx, yy, xy]), srr, stt


def test_arrays_give_the_field_the_vtu_holds(tl, source):
    points, tri, stress, _, _ = lame_arrays()
    from_arrays = tl.Field(points, tri, stress)
    from_file = tl.Field.read(source / LAME)
    np.testing.assert_array_equal(from_arrays.points, from_file.points)
    np.testing.assert_array_equal(from_arrays.triangles, from_file.triangles)
    np.testing.assert_array_equal(from_arrays.tensors, from_file.tensors)
    assert from_arrays.digest == from_file.digest


def test_meshio_mesh_gives_the_same_field(tl, source):
    import meshio
    mesh = meshio.read(source / LAME)
    assert tl.Field.from_meshio(mesh).digest == tl.Field.read(source / LAME).digest
    assert tl.Field.from_meshio(mesh, array="stress").digest == tl.Field.read(source / LAME).digest


def test_eigen_decomposition_is_the_closed_form(tl):
    points, tri, stress, srr, stt = lame_arrays()
    f = tl.Field(points, tri, stress)
    # λ1 = σθθ > λ2 = σrr everywhere in the annulus; the major direction is the hoop direction.
    np.testing.assert_allclose(f.eigenvalues[:, 0], stt, rtol=0, atol=1e-12)
    np.testing.assert_allclose(f.eigenvalues[:, 1], srr, rtol=0, atol=1e-12)
    hoop = np.column_stack([-points[:, 1], points[:, 0]]) / np.hypot(*points.T)[:, None]
    np.testing.assert_allclose(np.abs(np.sum(f.eigenvectors[:, 0] * hoop, axis=1)), 1, atol=1e-9)
    np.testing.assert_allclose(np.sum(f.eigenvectors[:, 0] * f.eigenvectors[:, 1], axis=1), 0,
                               atol=1e-12)
    np.testing.assert_allclose(f.tau, stt - srr, atol=1e-12)
    A = f.relative_shear_constant
    np.testing.assert_allclose(A, 0.05 * f.lambda_ref, rtol=1e-12)  # the scene's "auto"
    np.testing.assert_allclose(f.tau_r, (stt - srr) / np.sqrt(stt**2 + srr**2 + A**2),
                               rtol=1e-12)


def test_every_tensor_layout_reads_the_same(tl):
    points, tri, stress, _, _ = lame_arrays()
    xx, yy, xy = stress.T
    zeros = np.zeros_like(xx)
    layouts = {
        "N×4 (xx, yy, zz, xy)": np.column_stack([xx, yy, np.full_like(xx, 7.0), xy]),
        "N×2×2": np.stack([np.column_stack([xx, xy]), np.column_stack([xy, yy])], axis=1),
        "N×3×3": np.stack([np.column_stack([xx, xy, zeros]), np.column_stack([xy, yy, zeros]),
                           np.column_stack([zeros, zeros, zeros])], axis=1),
        "N×6 (VTK)": np.column_stack([xx, yy, zeros, xy, zeros, zeros]),
    }
    want = tl.Field(points, tri, stress).tensors
    for name, tensors in layouts.items():
        np.testing.assert_array_equal(tl.Field(points, tri, tensors).tensors, want, err_msg=name)


def test_views_share_the_fields_memory_and_are_read_only(tl):
    points, tri, stress, _, _ = lame_arrays()
    f = tl.Field(points, tri, stress)
    p = f.points
    assert p.base is not None and not p.flags.writeable and not p.flags.owndata
    with pytest.raises(ValueError):
        p[0, 0] = 5.0
    t = f.tensors
    np.testing.assert_array_equal(t[:, 0, 1], t[:, 1, 0])  # the symmetric matrix, one memory
    np.testing.assert_array_equal(t[:, 0, 0], stress[:, 0])  # xx
    np.testing.assert_array_equal(t[:, 1, 1], stress[:, 1])  # yy
    np.testing.assert_array_equal(t[:, 0, 1], stress[:, 2])  # xy
    del f  # the views keep the field alive
    assert np.isfinite(p).all() and p.shape == (648, 2)


def test_a_linear_field_per_triangle_is_fitted_exactly_at_the_points(tl):
    # σ = (1 + x, 2 − y, 0.5 x y)… linear parts only: xx = 1 + x, yy = 2 − y, xy = 0.3 x + 0.1 y.
    n = 9
    g = np.linspace(-1, 1, n)
    X, Y = np.meshgrid(g, g)
    points = np.column_stack([X.ravel(), Y.ravel()])
    tri = []
    for i in range(n - 1):
        for j in range(n - 1):
            a = i * n + j
            tri += [[a, a + 1, a + n + 1], [a, a + n + 1, a + n]]
    tri = np.array(tri)

    def sigma(p):
        return np.column_stack([1 + p[:, 0], 2 - p[:, 1], 0.3 * p[:, 0] + 0.1 * p[:, 1]])

    per_cell = tl.Field(points, tri, sigma(points[tri].mean(axis=1)), point_data=False)
    per_point = tl.Field(points, tri, sigma(points))
    np.testing.assert_allclose(per_cell.tensors, per_point.tensors, atol=1e-12)
    assert any("fitted" in note for note in per_cell.notes)


def test_builtin_field_is_the_commands(tl, cli, tmp_path):
    f = tl.Field.builtin(load="one-point", resolution="33")
    cli("field", "--load", "one-point", "--resolution", "33", "-o", tmp_path / "one.vtu")
    assert f.digest == tl.Field.read(tmp_path / "one.vtu").digest
    assert f.points.shape == (33 * 33, 2)
