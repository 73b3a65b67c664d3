#!/usr/bin/env python3
"""Checks the include rule of docs/architecture.md: a stage under src/ includes only stages
below it (and itself). Prints each violation as file:line and exits 1 if there is any.

    tools/check_layers.py [src-dir]
"""
import pathlib
import re
import sys

# Lower number = lower stage. Stages on one level may not include each other.
LEVEL = {
    "core": 0, "field": 1, "sources": 2, "topology": 2, "phase": 3, "segmentation": 3, "cells": 4,
    "shading": 5, "glyphs": 6, "render": 7, "post": 8, "output": 8, "figure": 8, "scene": 9,
    "pipeline": 10, "app": 11,
}

def main() -> int:
    src = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "src")
    bad = []
    for path in sorted(src.rglob("*")):
        if path.suffix not in (".h", ".cpp") or path.parent.name not in LEVEL:
            continue
        stage = path.parent.name
        for n, line in enumerate(path.read_text().splitlines(), 1):
            m = re.match(r'\s*#include "([a-z_]+)/', line)
            if not m or m.group(1) not in LEVEL or m.group(1) == stage:
                continue
            if LEVEL[m.group(1)] >= LEVEL[stage]:
                bad.append(f"{path}:{n}: {stage} includes {m.group(1)} ({line.strip()})")
    for b in bad:
        print(b)
    print(f"check_layers: {len(bad)} upward or sideways includes")
    return 1 if bad else 0

if __name__ == "__main__":
    sys.exit(main())
