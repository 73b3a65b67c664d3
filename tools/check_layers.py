#!/usr/bin/env python3
"""Checks the include rule of docs/architecture.md: a stage under src/ includes only stages
below it (and itself). Prints each violation as file:line and exits 1 if there is any, or if a
folder under src/ is not in LEVEL (a new stage must be given its level here).

    tools/check_layers.py [src-dir] [--doc docs/architecture.md] [--write-doc]

--doc also checks that the level picture in the document (between the markers
<!-- levels --> and <!-- /levels -->) is the one LEVEL gives; --write-doc writes it there.
"""
import argparse
import pathlib
import re
import sys

# Lower number = lower stage. Stages on one level may not include each other.
LEVEL = {
    "core": 0, "field": 1, "sources": 2, "topology": 2, "phase": 3, "segmentation": 3, "cells": 4,
    "shading": 5, "glyphs": 6, "render": 7, "post": 8, "output": 8, "figure": 8, "scene": 9,
    "pipeline": 10, "app": 11, "python": 11,
}
BEGIN, END = "<!-- levels -->", "<!-- /levels -->"


def picture() -> str:
    """The levels, top to bottom, as the document shows them."""
    rows = ["```", "level  stages (each includes only stages on lower levels)"]
    for level in sorted(set(LEVEL.values()), reverse=True):
        names = [name for name, lv in LEVEL.items() if lv == level]
        rows.append(f"{level:>5}  {', '.join(names)}")
    rows.append("```")
    return "\n".join(rows)


def check_includes(src: pathlib.Path) -> list:
    bad = []
    for folder in sorted(p for p in src.iterdir() if p.is_dir()):
        has_code = any(f.suffix in (".h", ".cpp") for f in folder.rglob("*"))
        if has_code and folder.name not in LEVEL:
            bad.append(f"{folder}: a stage folder with no level (add it to LEVEL in {__file__})")
    for path in sorted(src.rglob("*")):
        if path.suffix not in (".h", ".cpp") or path.parent.name not in LEVEL:
            continue
        stage = path.parent.name
        for n, line in enumerate(path.read_text().splitlines(), 1):
            m = re.match(r'\s*#include "([a-z_]+)/', line)
            if not m:
                continue
            if m.group(1) not in LEVEL:
                bad.append(f"{path}:{n}: includes {m.group(1)}/, which is no stage ({line.strip()})")
            elif m.group(1) != stage and LEVEL[m.group(1)] >= LEVEL[stage]:
                bad.append(f"{path}:{n}: {stage} includes {m.group(1)} ({line.strip()})")
    return bad


def check_doc(doc: pathlib.Path, write: bool) -> list:
    text = doc.read_text()
    if BEGIN not in text or END not in text:
        return [f"{doc}: no {BEGIN} … {END} block for the level picture"]
    head, rest = text.split(BEGIN, 1)
    body, tail = rest.split(END, 1)
    wanted = "\n" + picture() + "\n"
    if body == wanted:
        return []
    if write:
        doc.write_text(head + BEGIN + wanted + END + tail)
        print(f"check_layers: wrote the level picture into {doc}")
        return []
    return [f"{doc}: the level picture differs from LEVEL (run {__file__} --doc {doc} --write-doc)"]


def main() -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("src", nargs="?", default="src")
    parser.add_argument("--doc")
    parser.add_argument("--write-doc", action="store_true")
    args = parser.parse_args()
    bad = check_includes(pathlib.Path(args.src))
    if args.doc:
        bad += check_doc(pathlib.Path(args.doc), args.write_doc)
    for b in bad:
        print(b)
    print(f"check_layers: {len(bad)} upward or sideways includes, unknown stages or stale pictures")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
