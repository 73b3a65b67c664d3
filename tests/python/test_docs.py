"""docs/python.md's worked example is examples/python_figure.py, and it makes the figure the page
shows."""
import os
import struct
import subprocess
import sys


def png_size(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_the_worked_example_is_the_example_file(source):
    doc = (source / "docs/python.md").read_text()
    block = doc.split("```python\n", 1)[1].split("```", 1)[0]
    assert block == (source / "examples/python_figure.py").read_text()


def test_the_example_makes_the_figure_the_page_shows(source, tmp_path):
    env = dict(os.environ, TENSORLOOM_CACHE=str(tmp_path / "cache"))
    r = subprocess.run([sys.executable, source / "examples/python_figure.py", tmp_path],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    made = (tmp_path / "kirsch.png").read_bytes()
    assert png_size(made) == png_size((source / "docs/images/python-kirsch.png").read_bytes())
    assert (tmp_path / "kirsch.pdf").read_bytes()[:5] == b"%PDF-"
