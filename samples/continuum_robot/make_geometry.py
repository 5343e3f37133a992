#!/usr/bin/python3
"""samples/continuum_robot/make_geometry.py: writes catheter.stl, the sample's continuum robot: a polymer
tube 300 mm long, 5 mm across, with a 2 mm lumen, lying along x from the origin. Units: metres."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
import meshgen  # noqa: E402

out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).with_name("catheter.stl")
meshgen.write_stl(out, meshgen.tube((0, 0, 0), (0.3, 0, 0), 0.0025, 0.001, segments=48, rings=60),
                  b"rodforge sample: continuum robot (m)")
print(f"wrote {out}")
