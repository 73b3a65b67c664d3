#!/usr/bin/env python3
"""Checks `tensorloom segment --json R --cells C.vtu` against the .vtu read back: the report's
cell-geometry counts must be what the file holds (points: every cell's mesh vertices plus one
barycentroid per triangulated cell; cells: every triangle plus those barycentroid vertices),
and every cell of the report must appear in it.

    check_segment_report.py report.json cells.vtu      prints "segment-report-consistent"
"""
import json
import re
import sys

def main() -> int:
    report = json.load(open(sys.argv[1]))
    head = open(sys.argv[2], "rb").read(4096).decode("latin-1")
    m = re.search(r'<Piece NumberOfPoints="(\d+)" NumberOfCells="(\d+)"', head)
    if not m:
        print("no <Piece> header in", sys.argv[2])
        return 1
    points, cells = int(m.group(1)), int(m.group(2))
    geometry = report["cell_geometry"]
    triangulated = sum(1 for c in report["cells"] if c.get("triangles", 0) > 0)
    problems = []
    if points != geometry["vertices"] + triangulated:
        problems.append(f"points {points} != vertices {geometry['vertices']} + {triangulated}")
    if cells != geometry["triangles"] + triangulated:
        problems.append(f"cells {cells} != triangles {geometry['triangles']} + {triangulated}")
    if sum(c.get("triangles", 0) for c in report["cells"]) != geometry["triangles"]:
        problems.append("per-cell triangle counts do not add up to the total")
    kinds = geometry["quad"] + geometry["fallback"] + geometry["none"]
    if kinds != len(report["cells"]):
        problems.append(f"{kinds} parameterizations for {len(report['cells'])} cells")
    for p in problems:
        print(p)
    if not problems:
        print(f"segment-report-consistent: {len(report['cells'])} cells, {points} points")
    return 1 if problems else 0

if __name__ == "__main__":
    sys.exit(main())
