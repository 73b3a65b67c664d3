"""Reads `tensorloom segment --trajectories X.csv` with the csv module and checks it as a user's
tool would see it: the header, both fields, every line's points consecutive and of one field,
and the spacing asked for (separation × the domain width) between the first lines of a field."""
import csv
import math
import sys

path, separation = sys.argv[1], float(sys.argv[2])
with open(path, newline="") as f:
    rows = list(csv.DictReader(f))
assert rows and list(rows[0].keys()) == ["line", "field", "point", "x", "y"], rows[:1]
lines = {}
for r in rows:
    lines.setdefault(int(r["line"]), []).append(r)
fields = set()
for i, pts in lines.items():
    assert [int(p["point"]) for p in pts] == list(range(len(pts))), f"line {i}: points out of order"
    assert len({p["field"] for p in pts}) == 1, f"line {i}: two fields"
    assert len(pts) >= 2, f"line {i}: a single point"
    fields.add(pts[0]["field"])
assert fields == {"major", "minor"}, fields
xs = [float(r["x"]) for r in rows]
ys = [float(r["y"]) for r in rows]
width = max(max(xs) - min(xs), max(ys) - min(ys))
d_sep = separation * width
# The second line of a field is seeded d_sep beside the first: its nearest point to the first
# line's points is about d_sep away (between d_test = 0.5 and 2 d_sep).
for field in ("major", "minor"):
    ids = [i for i, pts in lines.items() if pts[0]["field"] == field][:2]
    a = [(float(p["x"]), float(p["y"])) for p in lines[ids[0]]]
    b = [(float(p["x"]), float(p["y"])) for p in lines[ids[1]]]
    nearest = min(math.dist(p, q) for p in b for q in a)
    assert 0.4 * d_sep <= nearest <= 2.0 * d_sep, (field, nearest, d_sep)
print(f"trajectories-csv-consistent: {len(lines)} lines, {len(rows)} points, d_sep {d_sep:.4g}")
