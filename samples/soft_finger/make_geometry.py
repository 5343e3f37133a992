#!/usr/bin/python3
"""samples/soft_finger/make_geometry.py: writes finger.stl, the sample's pneumatic bending actuator.

A silicone bar 80 x 16 x 12 mm (x along the finger, z up, the base face at x = 0) with a closed air
chamber 70 x 8 x 4 mm inside it, 2.5 mm above the bar's mid-plane, so that pressure bends the finger
downwards. The chamber is a second, inner shell: the importer keeps it as a void and the topology stage
as a hole in every section through it. Units: millimetres. Standard library only.
"""
import struct
import sys
from pathlib import Path


def box(x0, x1, y0, y1, z0, z1, inward=False):
    """12 triangles of an axis-aligned box, counter-clockwise seen from outside (or inside for a void)."""
    p = [(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = []
    for a, b, c, d in quads:
        for t in ((a, b, c), (a, c, d)):
            tris.append(tuple(p[i] for i in (t[::-1] if inward else t)))
    return tris


def subdivide(tris, n):
    """Splits every triangle into n^2 (finer sections, no change of shape)."""
    out = []
    for a, b, c in tris:
        def at(i, j):
            return tuple(a[k] + (b[k] - a[k]) * i / n + (c[k] - a[k]) * j / n for k in range(3))
        for i in range(n):
            for j in range(n - i):
                out.append((at(i, j), at(i + 1, j), at(i, j + 1)))
                if i + j + 1 < n:
                    out.append((at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)))
    return out


def write_stl(path, tris):
    with open(path, "wb") as f:
        f.write(b"rodforge sample: soft finger (mm)".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", 0.0, 0.0, 0.0))
            for v in t:
                f.write(struct.pack("<3f", *v))
            f.write(b"\0\0")


def main():
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).with_name("finger.stl")
    outer = box(0.0, 80.0, -8.0, 8.0, -6.0, 6.0)
    chamber = box(5.0, 75.0, -4.0, 4.0, 0.5, 4.5, inward=True)
    write_stl(out, subdivide(outer, 4) + subdivide(chamber, 4))
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
