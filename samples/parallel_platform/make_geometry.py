#!/usr/bin/python3
"""samples/parallel_platform/make_geometry.py: writes platform.gltf, the sample's 3-RPS parallel mechanism:
a base disc, three legs at 120 degrees (each a lower tube and an upper rod sliding in it) and a steel
payload disc on top, with marker nodes (empty nodes) where the joints go: R1..R3 at the leg feet (z axis
tangent to the base circle: the hinge axis), P1..P3 on the legs (z axis along the leg: the slide) and
S1..S3 at the leg tops (ball joints). glTF 2.0 with its buffer embedded; metres."""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
import meshgen  # noqa: E402

out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).with_name("platform.gltf")
R_LEGS = 0.15
parts = [("base", meshgen.tube((0, 0, -0.02), (0, 0, 0), 0.25, segments=64)),
         ("payload", meshgen.tube((0, 0, 0.33), (0, 0, 0.35), 0.2, segments=64))]
markers = []
for i in range(3):
    a = 2 * math.pi * i / 3
    x, y = R_LEGS * math.cos(a), R_LEGS * math.sin(a)
    parts.append((f"leg{i + 1}_lower", meshgen.tube((x, y, 0.0), (x, y, 0.2), 0.02, 0.0, segments=32)))
    parts.append((f"leg{i + 1}_upper", meshgen.tube((x, y, 0.2), (x, y, 0.33), 0.012, 0.0, segments=32)))
    markers.append((f"R{i + 1}", (x, y, 0.0), meshgen.quat_from_z((-math.sin(a), math.cos(a), 0.0))))
    markers.append((f"P{i + 1}", (x, y, 0.2), meshgen.quat_from_z((0.0, 0.0, 1.0))))
    markers.append((f"S{i + 1}", (x, y, 0.33), meshgen.quat_from_z((0.0, 0.0, 1.0))))
meshgen.write_gltf(out, parts, markers)
print(f"wrote {out}")
