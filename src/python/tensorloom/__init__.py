"""tensorloom from Python: stress fields from numpy, meshio or files, scenes as dicts, renders
as numpy arrays and as every file the command writes. docs/python.md is the guide.

    import tensorloom as tl
    field = tl.Field(points, triangles, stresses)          # N×2, M×3, N×3 (xx, yy, xy)
    scene = tl.load_scene("scenes/default.json")            # a dict; edit it freely
    scene["film"]["width"] = 512
    image = tl.render(scene, field, spp=4)
    image.rgba.shape, image.channels["tauR"]                # (H, W, 4), (H, W)
    image.write("figure.exr", "figure.png")

The compiled part (_tensorloom) runs the command's own pipeline: a scene is validated by the
same reader with the same messages (raised as SceneError), renders share the command's cache,
and a file written here is the command's file bit for bit.
"""

import json as _json
import os as _os
import pathlib as _pathlib
import tempfile as _tempfile

from . import _tensorloom as _core
from ._tensorloom import Field, Image  # noqa: F401  (the public names)

__version__ = _core.__version__
__all__ = ["Field", "Image", "Scene", "Segmentation", "Error", "SceneError", "render", "segment",
           "load_scene", "check_scene", "presets", "preset", "read_exr"]


class Error(ValueError):
    """An error the user can fix, with the command's message as its text and its parts:
    `file` (the file concerned, or a name for arrays and dicts), `place` (where in it),
    `message` (what was wrong) and `fix` (what to do about it)."""

    def __init__(self, text, file="", place="", message="", fix=""):
        super().__init__(text)
        self.file, self.place, self.message, self.fix = file, place, message, fix


class SceneError(Error):
    """An error in a scene (a dict or a file): `key` is the key path at fault ("film.spp")."""

    @property
    def key(self):
        return self.place


# -- scenes ------------------------------------------------------------------------------------

_DICT_SCENE = "<scene>"  # how a scene given as a dict is named in errors


class Scene(dict):
    """A scene file's JSON as a dict, remembering the file: its relative paths (field.file,
    presets beside it) stay relative to that file's folder when the dict is rendered."""

    def __init__(self, data=(), path=None):
        super().__init__(data)
        self.path = path


def load_scene(path):
    """The scene file as a Scene (a dict with the file's keys, nothing resolved)."""
    with open(path, encoding="utf-8") as f:
        return Scene(_json.load(f), _os.fspath(path))


def _json_default(value):
    if hasattr(value, "tolist"):  # numpy arrays and scalars
        return value.tolist()
    raise TypeError(f"{type(value).__name__} is not a JSON value")


def _source(scene):
    """(json text, path) for the compiled reader: a path is read as a file, a dict as JSON."""
    if isinstance(scene, (str, _os.PathLike)):
        return "", _os.fspath(scene)
    if not isinstance(scene, dict):
        raise TypeError("a scene is a dict (the JSON's keys) or a scene file's path")
    path = getattr(scene, "path", None) or _DICT_SCENE
    return _json.dumps(scene, default=_json_default), path


def _overrides(size=None, spp=None, crop=None, set=None):
    """The command's shorthands as key.path=value overrides (--size, --spp, --crop, --set)."""
    out = []
    if size is not None:
        if isinstance(size, str):
            size = tuple(int(v) for v in size.lower().split("x"))
        elif isinstance(size, int):
            size = (size, 0)
        out += [f"film.width={int(size[0])}", f"film.height={int(size[1])}"]
    if spp is not None:
        out.append(f"film.spp={int(spp)}")
    if crop is not None:
        out.append("film.crop=" + _json.dumps([int(v) for v in crop]))
    for key, value in (set or {}).items():
        text = value if isinstance(value, str) else _json.dumps(value, default=_json_default)
        out.append(f"{key}={text}")
    return out


def check_scene(scene, *, size=None, spp=None, crop=None, set=None):
    """The scene validated as a render would read it (presets expanded, overrides applied), as
    a dict; raises SceneError naming the key otherwise."""
    text, path = _source(scene)
    return _json.loads(_core._resolve_scene(text, path, _overrides(size, spp, crop, set)))


def presets():
    """The material presets a scene can name ({"preset": NAME}), first found first."""
    names = []
    for folder in _core._material_search_path(""):
        for p in sorted(_pathlib.Path(folder).glob("*.json")):
            if p.stem not in names:
                names.append(p.stem)
    return names


def preset(name):
    """A material preset's JSON (a layer, a list of layers, or glyphs), to edit and use."""
    for folder in _core._material_search_path(""):
        p = _pathlib.Path(folder) / f"{name}.json"
        if p.is_file():
            return _json.loads(p.read_text(encoding="utf-8"))
    raise Error(f'no material preset "{name}". Fix: presets: {", ".join(presets())}',
                "", "preset", f'no material preset "{name}"', "presets: " + ", ".join(presets()))


# -- fields ------------------------------------------------------------------------------------

def _read(path, array="", components="", time="", cut=None):
    """A field from any file the command reads (VTK, XDMF, Exodus, collections); `cut` a
    solid's plane: dict(origin=(x, y, z), normal=(x, y, z), up=(x, y, z) optional)."""
    cut = cut or {}
    return Field._read(_os.fspath(path), array, components, str(time),
                       list(cut.get("origin", ())), list(cut.get("normal", ())),
                       list(cut.get("up", ())))


def _builtin(**params):
    """A built-in Boussinesq field; the keys of a scene's field.builtin (load, plane,
    resolution, magnitude, poisson, half_separation, load_at, min_depth)."""
    return Field._builtin(_json.dumps({"builtin": params}, default=_json_default))


def _from_meshio(mesh, array=None, components=None):
    """A field from a meshio.Mesh: its points, its triangle cells and a tensor array from its
    point data (else its cell data on the triangles); `array` names it, else the only array
    named like stress."""
    import numpy as np

    triangles = [c.data for c in mesh.cells if c.type == "triangle"]
    if not triangles:
        raise Error("the mesh has no triangle cells. Fix: triangulate it (meshio keeps quads)",
                    "meshio.Mesh", "cells", "no triangle cells", "triangulate it")
    tri = np.concatenate(triangles)
    point = dict(mesh.point_data)
    cell = {k: np.concatenate([d for c, d in zip(mesh.cells, v) if c.type == "triangle"])
            for k, v in mesh.cell_data.items()}
    if array is None:
        named = [k for k in list(point) + list(cell) if "stress" in k.lower() or
                 "sigma" in k.lower()]
        if len(named) != 1:
            raise Error(f"name the tensor array: arrays {sorted(set(point) | set(cell))}",
                        "meshio.Mesh", "array", "which array holds the stress",
                        "Field.from_meshio(mesh, array=NAME)")
        array = named[0]
    if array in point:
        data, point_data = point[array], True
    elif array in cell:
        data, point_data = cell[array], False
    else:
        raise Error(f'no array "{array}" in the mesh', "meshio.Mesh", "array",
                    f'no array "{array}"', f"arrays: {sorted(set(point) | set(cell))}")
    data = np.asarray(data, dtype=float)
    if data.ndim == 1:
        raise Error(f'"{array}" is a scalar array', "meshio.Mesh", array, "a scalar array",
                    "name the tensor array")
    return Field(np.asarray(mesh.points, dtype=float), tri, data, point_data=point_data)


Field.read = staticmethod(_read)
Field.builtin = staticmethod(_builtin)
Field.from_meshio = staticmethod(_from_meshio)


# -- renders -----------------------------------------------------------------------------------

def render(scene, field=None, *, size=None, spp=None, crop=None, set=None, threads=0,
           cache_dir=None, use_cache=True, progress=None):
    """Renders a scene (a dict, a Scene or a scene file's path) into memory, as the command
    renders it; `field` replaces the scene's field block (its scale and unit keys still
    apply). size (W, H), "WxH" or W; spp; crop (x0, y0, x1, y1); set {"key.path": value} —
    the command's --size, --spp, --crop and --set. progress(done, total) is called with tiles
    done, on this thread. Ctrl-C stops the render (KeyboardInterrupt)."""
    text, path = _source(scene)
    return _core._render(text, path, _overrides(size, spp, crop, set), field, int(threads),
                         _os.fspath(cache_dir) if cache_dir else "", bool(use_cache), progress)


def _write(self, *files, threads=0):
    """Writes the render to files, by extension: .exr (colour and data channels), .png,
    .tif/.tiff, .pdf, .svg (figure pages as the scene's annotations say) — each appears under
    its name only when complete, as the command's do."""
    if len(files) == 1 and isinstance(files[0], (list, tuple)):
        files = files[0]
    self._write([_os.fspath(f) for f in files], int(threads))


def _repr_png_(self):
    """The picture, for Jupyter: the PNG the command would write."""
    with _tempfile.TemporaryDirectory() as d:
        p = _os.path.join(d, "image.png")
        self._write([p], 0)
        with open(p, "rb") as f:
            return f.read()


def _image_repr(self):
    w, h = self.size
    x0, y0, x1, y1 = self.window
    crop = "" if (x0, y0, x1, y1) == (0, 0, w, h) else f", window {self.window}"
    return f"<tensorloom.Image {w}x{h}{crop}>"


def read_exr(path):
    """An EXR tensorloom wrote, as an Image: its colour and data channels as arrays (an
    image read back is not written again: copy the file)."""
    return _core.read_exr(_os.fspath(path))


Image.write = _write
Image._repr_png_ = _repr_png_
Image.__repr__ = _image_repr


# -- segmentations -----------------------------------------------------------------------------

class Segmentation:
    """A field's segmentation (the report `tensorloom segment --json` writes, in `report`):

    degenerate_points  N×2 positions; degenerate_types their types (wedge, trisector, …)
    lines              [{"kind": "separatrix" | "refinement" | "boundary", "field": "major" |
                       "minor", "points": K×2}]
    cells              [{"id", "class", "polygon": K×2, "barycentroid": (x, y), "area"}]
    quality            the alignment and width measures (a dict)
    """

    def __init__(self, report, polygons):
        import numpy as np

        self.report = report
        points = report["degenerate_points"]
        self.degenerate_points = np.array([[p["x"], p["y"]] for p in points], dtype=float)
        self.degenerate_points = self.degenerate_points.reshape(len(points), 2)
        self.degenerate_types = [p["type"] for p in points]
        self.lines = []
        for kind, key in (("separatrix", "separatrices"), ("refinement", "refinement_lines")):
            for line in report.get(key, []):
                pts = np.array([[q["x"], q["y"]] if isinstance(q, dict) else q
                                for q in line["points"]], dtype=float).reshape(-1, 2)
                self.lines.append({"kind": kind, "field": line.get("field"), "points": pts})
        self.cells = []
        for c, polygon in zip(report["cells"], polygons):
            b = c.get("barycentroid")
            self.cells.append({"id": c["id"], "class": c["class"], "polygon": polygon,
                               "barycentroid": (b["x"], b["y"]) if b else None,
                               "area": c["area"]})
        self.quality = report.get("quality", {})
        self.from_cache = report.get("from_cache", False)

    def __repr__(self):
        return (f"<tensorloom.Segmentation: {len(self.degenerate_points)} degenerate points, "
                f"{len(self.lines)} lines, {len(self.cells)} cells>")


def segment(field, *, lambda_ref=None, relative_shear_constant=None, threads=0, cache_dir=None,
            use_cache=True, **params):
    """Segments a field as `tensorloom segment` does, through the same cache. params are the
    segmentation keys of a scene (refine={...}, topology={...}, degenerate={...});
    lambda_ref and relative_shear_constant the field's scale (default: automatic)."""
    report, polygons = _core._segment(field, _json.dumps(params, default=_json_default),
                                      lambda_ref, relative_shear_constant, int(threads),
                                      _os.fspath(cache_dir) if cache_dir else "", bool(use_cache))
    return Segmentation(_json.loads(report), polygons)
