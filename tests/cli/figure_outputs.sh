#!/bin/sh
# PDF, SVG and PNG figures read back with real tools: pdfinfo (page size = the film's 100 mm),
# pdffonts (embedded), pdftotext (the colour bar's title and its ticks for the range [0, 1]),
# pdfimages (one image, the film's pixels), an XML parse of the SVG (its groups) and
# rsvg-convert, iinfo (the PNG page's resolution: 200 px on 100 mm = 50.8 dpi).
#   figure_outputs.sh TENSORLOOM SCENES_DIR CACHE_DIR
set -eu
T=$1 SCENES=$2 CACHE=$3
rm -f fig.pdf fig.svg fig.png fig_svg.png
"$T" render "$SCENES/fig2-topology.json" -q --size 200x0 --spp 1 --cache-dir "$CACHE" \
  --set 'film.size_mm=[100,0]' --set 'annotations={"placement": "inside-bottom-right"}' \
  --set 'layers.0={"type": "color", "scalar": "tauR", "map": "blue-red", "range": [0, 1]}' \
  -o fig.pdf -o fig.svg -o fig.png
pdfinfo fig.pdf | grep -E '^Page size: +283\.46[0-9]* x ' >/dev/null || { pdfinfo fig.pdf; echo "page size is not 100 mm wide"; exit 1; }
if pdffonts fig.pdf | tail -n +3 | grep -v ' yes ' ; then echo "a font is not embedded"; exit 1; fi
text=$(pdftotext fig.pdf - | tr '\n' ' ')
for want in "relative shear τR" " 0.0 " " 0.2 " " 0.4 " " 0.6 " " 0.8 " " 1.0 " "major separatrix" "topology"; do
  case "$text" in *"$want"*) ;; *) echo "pdftotext lacks '$want': $text"; exit 1 ;; esac
done
height=$(iinfo fig.png | sed -E 's/.*: +[0-9]+ x +([0-9]+),.*/\1/')
images=$(pdfimages -list fig.pdf | tail -n +3)
[ "$(echo "$images" | wc -l)" -eq 1 ] || { echo "expected one image: $images"; exit 1; }
echo "$images" | grep -E "^ +1 +0 +image +200 +$height +rgb" >/dev/null || { echo "image is not 200x$height: $images"; exit 1; }
python3 - <<'PY'
import xml.etree.ElementTree as ET
svg = ET.parse("fig.svg").getroot()
ids = {g.get("id") for g in svg.iter("{http://www.w3.org/2000/svg}g")}
need = {"topology", "major-separatrices", "minor-separatrices", "annotations", "color-bar-1",
        "topology-legend", "scale-bar"}
assert need <= ids, f"SVG groups missing: {need - ids}"
texts = [t.text for t in svg.iter("{http://www.w3.org/2000/svg}text")]
assert "relative shear τR" in texts and "0.6" in texts, texts
assert abs(float(svg.get("width").removesuffix("pt")) - 283.465) < 0.01, svg.get("width")
PY
rsvg-convert fig.svg -o fig_svg.png
iinfo -v fig.png | grep -E 'XResolution: 50\.8$' >/dev/null || { iinfo -v fig.png; exit 1; }
echo figure-outputs-ok
