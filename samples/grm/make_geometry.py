#!/usr/bin/python3
"""samples/grm/make_geometry.py: writes grm.gltf, a CAD model of the paper's generic robotic mechanism (GRM):
each rigid body as a bar between the joints it carries (the coupler as a triangular plate through its three),
so that its centre of gravity is the centroid of those joints as in the paper's model, and a marker node (an
empty node) at every joint with its z axis along the joint's axis. Metres."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
import meshgen  # noqa: E402

P = {"0": (0, 0, 0), "1": (0.2, 0.6, 0), "2p": (1.0, 1.0, 0), "3p": (1.2, 0, 0), "2": (0, 1, 0),
     "3": (0.2, 1.5, 0), "4": (0.5, 1.3, 0.2), "5": (0.8, 1.6, 0.2)}
W = 0.03
parts = [("crank", meshgen.bar(P["0"], P["1"], W)),
         ("coupler", meshgen.prism([P["1"][:2], P["2p"][:2], P["2"][:2]], -W / 2, W / 2)),
         ("rocker", meshgen.bar(P["2p"], P["3p"], W)),
         ("guide", meshgen.bar(P["2"], P["3"], W)),
         ("slider", meshgen.bar(P["3"], P["4"], W)),
         ("wrist", meshgen.bar(P["4"], P["5"], W))]
z = meshgen.quat_from_z((0, 0, 1))
slide = (0.3713906763541037, 0.9284766908852594, 0.0)  # along 2 -> 3
markers = [("J0", P["0"], z), ("J1", P["1"], z), ("J2p", P["2p"], z), ("J3p", P["3p"], z), ("J2", P["2"], z),
           ("J3", P["3"], meshgen.quat_from_z(slide)), ("J4", P["4"], z), ("J5", P["5"], meshgen.quat_from_z((1, 0, 0)))]
out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).with_name("grm.gltf")
meshgen.write_gltf(out, parts, markers)
print(f"wrote {out}")
