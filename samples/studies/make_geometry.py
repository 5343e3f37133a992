#!/usr/bin/python3
"""samples/studies/make_geometry.py: writes finger_wall_W.stl, the soft finger of samples/soft_finger with
walls W mm thick around its air chamber, for the wall thicknesses the finger study varies.

The bar is the sample finger's, 80 x 16 x 12 mm (x along the finger, z up, the base face at x = 0). The
chamber runs from x = 5 to 75 mm, 0.5 mm above the mid-plane, and its side and top walls are W thick: it
spans y in [-(8 - W), 8 - W] and z in [0.5, 6 - W]. Thinner walls give a larger chamber further from the
neutral axis and a softer section. Units: millimetres. Standard library only.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "soft_finger"))
from make_geometry import box, subdivide, write_stl  # noqa: E402

WALLS_MM = ("1.5", "2", "2.5")  # as the study's ${wall} writes them into the file name


def main():
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent
    for text in WALLS_MM:
        w = float(text)
        outer = box(0.0, 80.0, -8.0, 8.0, -6.0, 6.0)
        chamber = box(5.0, 75.0, -(8.0 - w), 8.0 - w, 0.5, 6.0 - w, inward=True)
        path = folder / f"finger_wall_{text}.stl"
        write_stl(path, subdivide(outer, 4) + subdivide(chamber, 4))
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
