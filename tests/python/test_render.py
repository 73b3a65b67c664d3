"""tensorloom.render and Image: the command's renders, bit for bit, and the arrays they hold."""
import json
import re

import numpy as np
import pytest
from conftest import small_scene


def test_files_written_from_python_are_the_commands_byte_for_byte(tl, cli, source, tmp_path):
    scene = source / "tests/suite/two-point-stripes.json"
    image = tl.render(scene, cache_dir=tmp_path / "c1")
    image.write(tmp_path / "py.exr", tmp_path / "py.png", tmp_path / "py.tif")
    cli("render", scene, "--cache-dir", tmp_path / "c2", "-q",
        "-o", tmp_path / "cli.exr", "-o", tmp_path / "cli.png", "-o", tmp_path / "cli.tif")
    for ext in ("exr", "png"):
        assert (tmp_path / f"py.{ext}").read_bytes() == (tmp_path / f"cli.{ext}").read_bytes(), ext
    # OpenImageIO stamps a TIFF with the time it was written (its DateTime tag, 19 characters
    # "YYYY:MM:DD hh:mm:ss", in two tags): every other byte is the same.
    stamp = re.compile(rb"\d{4}:\d\d:\d\d \d\d:\d\d:\d\d")
    py, cli_tif = ((tmp_path / f"{n}.tif").read_bytes() for n in ("py", "cli"))
    assert stamp.findall(py)  # (twice: the TIFF tag and its Exif copy)
    assert stamp.sub(b"#" * 19, py) == stamp.sub(b"#" * 19, cli_tif)


def test_arrays_are_the_exrs_pixels(tl, cli, source, tmp_path):
    scene = source / "tests/suite/two-point-stripes.json"
    image = tl.render(scene, cache_dir=tmp_path / "c")
    cli("render", scene, "--cache-dir", tmp_path / "c", "-q", "-o", tmp_path / "cli.exr")
    exr = tl.read_exr(tmp_path / "cli.exr")
    assert image.size == exr.size == (96, 80) and image.rgba.shape == (80, 96, 4)
    # Colour is stored as half: the render's floats rounded to half are the file's values.
    np.testing.assert_array_equal(image.rgba.astype(np.float16).astype(np.float32), exr.rgba)
    assert set(image.channels) == set(exr.channels)
    for name, values in image.channels.items():  # 32-bit channels: stored exactly
        np.testing.assert_array_equal(values, exr.channels[name], err_msg=name)
    assert image.channels["cell.id"].dtype == np.uint32
    assert (image.rgba[..., 3] > 0).all()  # an opaque background


def test_a_dict_scene_renders_as_its_file(tl, source, tmp_path):
    path = source / "tests/suite/two-point-stripes.json"
    from_file = tl.render(path, cache_dir=tmp_path / "c")
    from_dict = tl.render(tl.load_scene(path), cache_dir=tmp_path / "c")
    plain = tl.render(json.loads(path.read_text()), cache_dir=tmp_path / "c")
    for other in (from_dict, plain):
        np.testing.assert_array_equal(from_file.rgba, other.rgba)


def test_edits_and_shorthands_are_the_commands_overrides(tl, cache):
    scene = small_scene()
    scene["film"]["width"] = 64
    a = tl.render(scene, size=(48, 40), spp=1, cache_dir=cache)
    assert a.size == (48, 40)
    b = tl.render(small_scene(), set={"film.width": 48, "film.height": 40, "film.spp": 1},
                  cache_dir=cache)
    np.testing.assert_array_equal(a.rgba, b.rgba)
    resolved = tl.check_scene(scene, size="48x40")
    assert resolved["film"]["width"] == 48 and resolved["film"]["height"] == 40


def test_a_crop_is_its_part_of_the_whole(tl, cache):
    whole = tl.render(small_scene(), cache_dir=cache)
    crop = tl.render(small_scene(), crop=(10, 20, 70, 60), cache_dir=cache)
    assert crop.window == (10, 20, 70, 60) and crop.size == (96, 80)
    np.testing.assert_array_equal(crop.rgba, whole.rgba[20:60, 10:70])
    np.testing.assert_array_equal(crop.channels["tauR"], whole.channels["tauR"][20:60, 10:70])


def test_a_field_from_numpy_renders_as_the_same_field_from_its_file(tl, cli, source, tmp_path):
    lame = source / "tests/data/writers/meshio_lame.vtu"
    import meshio

    mesh = meshio.read(lame)
    field = tl.Field(mesh.points[:, :2], mesh.cells_dict["triangle"], mesh.point_data["stress"])
    scene = {"field": {"file": str(lame)}, "film": {"width": 64, "spp": 1},
             "layers": [{"preset": "relative-shear"}, {"preset": "stripe-major", "period_px": 6}]}
    from_numpy = tl.render(scene, field, cache_dir=tmp_path / "c")
    from_file = tl.render(scene, cache_dir=tmp_path / "c")
    np.testing.assert_array_equal(from_numpy.rgba, from_file.rgba)
    np.testing.assert_array_equal(from_numpy.channels["lambda1"], from_file.channels["lambda1"])
    # The provenance says the field came from Python; the command will not pretend to redo it.
    recorded = json.loads(from_numpy.provenance)
    assert recorded["field"]["given"] == "arrays from Python"
    assert not any(i["file"].endswith("meshio_lame.vtu") for i in recorded["inputs"])
    assert "given" not in json.loads(from_file.provenance)["field"]
    from_numpy.write(tmp_path / "numpy.exr")
    r = cli("render", "--from", tmp_path / "numpy.exr", "-o", tmp_path / "again.exr", check=False)
    assert r.returncode == 2 and "its field was given in memory (arrays from Python)" in r.stderr


def test_jupyter_shows_the_commands_png(tl, cli, source, tmp_path):
    scene = source / "tests/suite/two-point-stripes.json"
    png = tl.render(scene, cache_dir=tmp_path / "c")._repr_png_()
    cli("render", scene, "--cache-dir", tmp_path / "c", "-q", "-o", tmp_path / "cli.png")
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and png == (tmp_path / "cli.png").read_bytes()


def test_a_render_shares_the_commands_cache(tl, cli, source, tmp_path):
    scene = source / "tests/suite/two-point-stripes.json"
    cli("render", scene, "--cache-dir", tmp_path / "c", "-q", "-o", tmp_path / "a.exr")
    seg = tl.segment(tl.Field.builtin(resolution="33"), cache_dir=tmp_path / "c")
    assert seg.from_cache  # the command's segmentation of the same field, same key


def test_figure_pages_are_written(tl, source, tmp_path):
    scene = tl.load_scene(source / "scenes/print/fig4c-double-column.json")
    scene["field"]["builtin"]["resolution"] = "65"
    image = tl.render(scene, size=(256, 0), spp=1, cache_dir=tmp_path / "c")
    image.write(tmp_path / "fig.pdf", tmp_path / "fig.svg")
    assert (tmp_path / "fig.pdf").read_bytes()[:5] == b"%PDF-"
    assert b"<svg" in (tmp_path / "fig.svg").read_bytes()[:400]


def test_trajectory_ids_are_the_exrs_and_name_lines(tl, cli, tmp_path):
    scene = {"field": {"builtin": {"resolution": "33"}}, "film": {"width": 64, "spp": 1},
             "layers": [{"type": "trajectories", "separation": 0.1, "line_width_px": 3}]}
    path = tmp_path / "lines.json"
    path.write_text(json.dumps(scene))
    image = tl.render(path, cache_dir=tmp_path / "c")
    cli("render", path, "--cache-dir", tmp_path / "c", "-q", "-o", tmp_path / "cli.exr")
    exr = tl.read_exr(tmp_path / "cli.exr")
    ids = image.channels["trajectory.id"]
    np.testing.assert_array_equal(ids, exr.channels["trajectory.id"])
    on = ids != 0xFFFFFFFF
    assert on.sum() > 100 and len(np.unique(ids[on])) > 5
    assert (image.rgba[..., 3][on] >= 0.4).all()  # a named pixel is covered by its line
    plain = tl.render({"field": {"builtin": {"resolution": "17"}}, "film": {"width": 16, "spp": 1}},
                      cache_dir=tmp_path / "c")
    assert "trajectory.id" not in plain.channels


def test_a_phase_period_raised_by_its_budget_is_a_warning(tl, tmp_path):
    # film.phase_memory_mb (issue 33): 6 px stripes over a 33² field at 96 px need its
    # triangles cut; a budget of 1 MB cannot, and the render says what it gave up.
    scene = small_scene()
    with pytest.warns(UserWarning, match=r"stripes: solved for \d+x the period asked"):
        tl.render(scene, set={"film.phase_memory_mb": 1}, use_cache=False)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tl.render(scene, use_cache=False)  # within the default budget: no warning
