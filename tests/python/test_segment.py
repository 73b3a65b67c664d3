"""tensorloom.segment against closed forms: the one-point load's single centre below the load
(Boussinesq: the stress is rotationally symmetric about it), its mirror symmetry."""
import numpy as np


def test_one_point_load_has_one_centre_under_the_load(tl, cache):
    field = tl.Field.builtin(load="one-point", resolution="65")
    seg = tl.segment(field, cache_dir=cache)
    assert seg.degenerate_types == ["centre"]
    np.testing.assert_allclose(seg.degenerate_points[0], [0, 0], atol=1e-9)
    assert seg.cells and all(c["polygon"].shape[1] == 2 for c in seg.cells)
    # The cells tile the domain [-1, 1]².
    assert abs(sum(c["area"] for c in seg.cells) - 4.0) < 1e-6
    for c in seg.cells:
        x, y = c["barycentroid"]
        assert -1 <= x <= 1 and -1 <= y <= 1
    assert {line["kind"] for line in seg.lines} <= {"separatrix", "refinement"}
    assert seg.quality["alignment"]["all"]["p99_degrees"] < 5


def test_mirrored_field_gives_mirrored_degenerate_points(tl, cache):
    field = tl.Field.builtin(load="two-point", resolution="65")
    p, t = field.points, field.triangles
    s = field.tensors
    mirrored = tl.Field(p * [-1, 1], t[:, ::-1], np.stack(
        [np.column_stack([s[:, 0, 0], -s[:, 0, 1]]), np.column_stack([-s[:, 0, 1], s[:, 1, 1]])],
        axis=1))
    a = tl.segment(field, cache_dir=cache).degenerate_points
    b = tl.segment(mirrored, cache_dir=cache).degenerate_points
    key = lambda q: tuple(np.round(q, 6))  # noqa: E731
    assert sorted(map(key, a * [-1, 1])) == sorted(map(key, b))


def test_the_report_is_the_commands(tl, cli, tmp_path):
    cli("segment", "--resolution", "33", "--cache-dir", tmp_path / "c", "-q",
        "--json", tmp_path / "seg.json")
    import json

    report = json.loads((tmp_path / "seg.json").read_text())
    seg = tl.segment(tl.Field.builtin(resolution="33"), cache_dir=tmp_path / "c")
    assert seg.from_cache
    for key in ("degenerate_points", "separatrices", "cells", "counts"):
        assert seg.report[key] == report[key], key
