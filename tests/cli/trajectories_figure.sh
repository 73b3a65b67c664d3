#!/bin/sh
# The trajectories layer in a figure (issue 38): the PDF holds the lines as vector paths over a
# backdrop image that has none of them (pdfimages: one image, and it is one colour: the layer
# alone on white), the SVG one <g> per field with its <path>s (dashed where compressed), and the
# render's raster lines (PNG from the EXR path) lie within a pixel of the PDF's vector ones
# rasterised by pdftoppm at the film's dpi (tests/cli/compare_line_art.py). The same for cross
# glyphs (glyphs.shape "cross": one <g id="glyph-crosses">, bars and filled heads).
#   trajectories_figure.sh TENSORLOOM PYTHON
set -eu
T=$1 PY=$2
here=$(dirname "$0")
rm -rf traj_fig && mkdir traj_fig && cd traj_fig
cat > lines.json <<'JSON'
{
  "field": {"builtin": {"load": "cantilever", "resolution": "161"}},
  "film": {"width": 800, "spp": 1, "dpi": 150, "background": [1, 1, 1, 1]},
  "layers": [{"type": "trajectories", "separation": 0.02, "line_width_px": 2, "color_by": "sign",
              "dashed_compression": true, "dash_px": 6}]
}
JSON
"$T" render lines.json -q --no-cache -o raster.png -o vector.pdf -o vector.svg
images=$(pdfimages -list vector.pdf | tail -n +3)
[ "$(echo "$images" | wc -l)" -eq 1 ] || { echo "expected one image: $images"; exit 1; }
pdfimages -png vector.pdf backdrop
oiiotool backdrop-000.png --printstats | grep -E 'Constant: Yes' >/dev/null ||
  { echo "the PDF's image is not a plain backdrop"; oiiotool backdrop-000.png --printstats; exit 1; }
"$PY" - <<'PY'
import xml.etree.ElementTree as ET
ns = "{http://www.w3.org/2000/svg}"
groups = {g.get("id"): g for g in ET.parse("vector.svg").getroot().iter(ns + "g")}
for field in ("major-trajectories", "minor-trajectories"):
    assert field in groups, f"no <g id='{field}'>: {sorted(k for k in groups if k)}"
    paths = list(groups[field].iter(ns + "path"))
    assert len(paths) >= 10, (field, len(paths))
dashed = [p for g in ("major-trajectories", "minor-trajectories")
          for p in groups[g].iter(ns + "path") if p.get("stroke-dasharray")]
assert dashed, "no compression run is dashed"
PY
oiiotool raster.png --pattern constant:color=1,1,1,1 800x80 4 --over --ch R,G,B -o raster.ppm
pdftoppm -r 150 vector.pdf vector
"$PY" "$here/compare_line_art.py" raster.ppm vector-1.ppm
cat > crosses.json <<'JSON'
{
  "field": {"builtin": {"load": "two-point", "resolution": "65"}},
  "film": {"width": 400, "spp": 1, "dpi": 150, "background": [1, 1, 1, 1]},
  "layers": [],
  "glyphs": {"placement": "grid", "grid": [10, 10], "shape": "cross", "line_width_px": 2}
}
JSON
"$T" render crosses.json -q --no-cache -o crosses.png -o crosses.pdf -o crosses.svg
"$PY" - <<'PY'
import xml.etree.ElementTree as ET
ns = "{http://www.w3.org/2000/svg}"
groups = {g.get("id"): g for g in ET.parse("crosses.svg").getroot().iter(ns + "g")}
paths = list(groups["glyph-crosses"].iter(ns + "path"))
filled = [p for p in paths if p.get("fill") not in (None, "none")]
assert len(paths) >= 300 and len(filled) == 2 * (len(paths) - len(filled)), (len(paths), len(filled))
PY
oiiotool crosses.png --pattern constant:color=1,1,1,1 400x400 4 --over --ch R,G,B -o crosses.ppm
pdftoppm -r 150 crosses.pdf crosses_pdf
"$PY" "$here/compare_line_art.py" crosses.ppm crosses_pdf-1.ppm
