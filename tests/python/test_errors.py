"""Errors arrive as Python exceptions with the command's messages."""
import json

import numpy as np
import pytest
from conftest import small_scene


def test_a_bad_scene_key_is_the_commands_message(tl, cli, tmp_path):
    scene = small_scene()
    scene["film"]["spp"] = -4
    with pytest.raises(tl.SceneError) as raised:
        tl.render(scene)
    assert raised.value.key == "film.spp"
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(scene))
    r = cli("render", path, "-o", tmp_path / "x.exr", check=False)
    assert r.returncode == 2
    # The same text after the file's name ("<scene>" for a dict).
    assert str(raised.value).replace("<scene>", str(path)) in r.stderr
    assert isinstance(raised.value, ValueError)


def test_an_unknown_key_names_the_fix(tl):
    scene = small_scene()
    scene["layers"][1]["colour"] = {"scalar": "tauR"}
    with pytest.raises(tl.SceneError) as raised:
        tl.check_scene(scene)
    assert raised.value.key == "layers.1.colour" and "color" in raised.value.fix


def test_a_missing_file_is_the_commands_message(tl, cli, tmp_path):
    missing = tmp_path / "nothing.vtu"
    with pytest.raises(tl.Error) as raised:
        tl.Field.read(missing)
    r = cli("info", missing, check=False)
    assert r.returncode == 2 and str(raised.value) in r.stderr
    assert raised.value.file == str(missing)


def test_bad_arrays_are_named(tl):
    points = np.array([[0, 0], [1, 0], [0, 1]], dtype=float)
    stress = np.ones((3, 3))
    with pytest.raises(tl.Error, match=r"triangles\[0\].*vertex index 3"):
        tl.Field(points, [[0, 1, 3]], stress)
    with pytest.raises(tl.Error, match="2 tensors for 3 points"):
        tl.Field(points, [[0, 1, 2]], stress[:2])
    with pytest.raises(tl.Error, match="N×3, N×4"):
        tl.Field(points, [[0, 1, 2]], np.ones((3, 5)))


def test_a_bad_segmentation_parameter_names_its_key(tl):
    with pytest.raises(tl.SceneError, match="refine.accuracy"):
        tl.segment(tl.Field.builtin(resolution="17"), use_cache=False,
                   refine={"accuracy": "fine"})


def test_an_unknown_preset_lists_those_that_exist(tl):
    assert "stripe-major" in tl.presets() and tl.preset("stripe-major")["type"] == "stripes"
    with pytest.raises(tl.Error, match="stripe-major"):
        tl.preset("stripes-majr")
