#!/usr/bin/python3
"""samples/hyper_redundant_arm/make_geometry.py: writes arm.obj, the sample's hyper-redundant arm: a base
block (x < 0), six aluminium links 100 x 40 x 40 mm end to end along x, and a flexible payload (a rubber
hose 400 mm long, 10 mm across) held at the last link's end. One OBJ object per part. Units: metres."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
import meshgen  # noqa: E402

out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).with_name("arm.obj")
parts = [("base", meshgen.box((0.1, 0.12, 0.12), (-0.05, 0, 0)))]
for i in range(6):
    parts.append((f"link{i + 1}", meshgen.box((0.1, 0.04, 0.04), (0.1 * i + 0.05, 0, 0))))
parts.append(("hose", meshgen.tube((0.6, 0, 0), (1.0, 0, 0), 0.005, 0.0, segments=32, rings=40)))
meshgen.write_obj(out, parts)
print(f"wrote {out}")
