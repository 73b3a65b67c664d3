"""Shared fixtures of the Python module's tests (run by ctest as `python.pytest`, which sets
PYTHONPATH to the build tree's python/ folder and TENSORLOOM_BIN to the command)."""
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def tl():
    import tensorloom

    return tensorloom


@pytest.fixture(scope="session")
def cli():
    """Runs the command; returns the CompletedProcess (text)."""
    binary = os.environ.get("TENSORLOOM_BIN")
    assert binary and os.path.exists(binary), "TENSORLOOM_BIN must name the tensorloom command"

    def run(*args, check=True):
        r = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
        if check:
            assert r.returncode == 0, r.stderr
        return r

    return run


@pytest.fixture(scope="session")
def source():
    return SOURCE


@pytest.fixture
def cache(tmp_path):
    """A cache folder of the test's own (tests run in parallel processes)."""
    return tmp_path / "cache"


def small_scene(resolution="33", width=96, height=80, spp=2):
    """The render tests' small scene (tests/suite/two-point-stripes.json) as a dict."""
    return {
        "field": {"builtin": {"resolution": resolution}},
        "camera": {"eye": [0.01, -0.02, 5], "target": [0.01, -0.02, 0], "width": 2.3},
        "film": {"width": width, "height": height, "spp": spp,
                 "background": [0.1, 0.2, 0.3, 1.0]},
        "layers": [
            {"type": "debug", "view": "tauR"},
            {"type": "stripes", "period_px": 6, "background": [0, 0, 0, 0], "opacity": 0.8},
        ],
    }
