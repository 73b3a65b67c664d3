"""Two renderings of the same line art (binary PPMs of one size, lines dark on white): every
pixel inked past one half in either has ink past one quarter within one pixel in the other, for
at least 99.5 % of such pixels; prints "line-art-within-a-pixel" and the fractions."""
import sys

import numpy as np


def read_ppm(path):
    data = open(path, "rb").read()
    magic, w, h, top, pixels = data.split(maxsplit=4)
    assert magic == b"P6", (path, magic)
    dtype = np.uint8 if int(top) < 256 else ">u2"
    return np.frombuffer(pixels, dtype=dtype).reshape(int(h), int(w), 3) / float(top)


def found_within_a_pixel(src, dst):
    """Of src's pixels inked past 0.5, the fraction with dst ink past 0.25 in their 3 × 3."""
    pad = np.pad(dst, 1)
    nearby = np.zeros_like(dst)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            nearby = np.maximum(nearby, pad[1 + dy:1 + dy + dst.shape[0], 1 + dx:1 + dx + dst.shape[1]])
    inked = src > 0.5
    return (nearby[inked] > 0.25).mean(), int(inked.sum())


a, b = (1 - read_ppm(p).min(axis=2) for p in sys.argv[1:3])
assert a.shape == b.shape, (a.shape, b.shape)
ab, na = found_within_a_pixel(a, b)
ba, nb = found_within_a_pixel(b, a)
print(f"{sys.argv[1]}: {na} inked pixels, {100 * ab:.2f} % near {sys.argv[2]}'s; "
      f"{sys.argv[2]}: {nb}, {100 * ba:.2f} % near")
assert na > 1000 and nb > 1000, "too little ink to compare"
assert ab >= 0.995 and ba >= 0.995, "the line art differs by more than a pixel"
print("line-art-within-a-pixel")
