"""samples/meshgen.py: the small mesh toolkit the samples' make_geometry.py scripts share (standard library
only, so that any Python 3 regenerates the geometry the samples ship).

Meshes are (vertices, triangles): lists of (x, y, z) tuples and of (i, j, k) index triples, counter-clockwise
seen from outside. Writers: binary STL (one part), OBJ (one named object per part: the importer makes each a
part), glTF 2.0 with an embedded buffer (a scene graph of named mesh nodes and empty marker nodes that the
project file can place joints on).
"""
import base64
import json
import math
import struct


def box(size, center=(0.0, 0.0, 0.0)):
    """Axis-aligned box of size (sx, sy, sz) around center."""
    sx, sy, sz = (s / 2 for s in size)
    cx, cy, cz = center
    V = [(cx + x, cy + y, cz + z) for x in (-sx, sx) for y in (-sy, sy) for z in (-sz, sz)]
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    F = []
    for a, b, c, d in quads:
        F += [(a, b, c), (a, c, d)]
    return V, F


def tube(start, end, r_outer, r_inner=0.0, segments=32, rings=2):
    """Straight cylinder (r_inner = 0) or tube from start to end, closed by end caps (annuli for a tube)."""
    sx, sy, sz = start
    d = [e - s for s, e in zip(start, end)]
    length = math.sqrt(sum(c * c for c in d))
    t = [c / length for c in d]
    # Two unit vectors normal to the axis.
    a = (1.0, 0.0, 0.0) if abs(t[0]) < 0.9 else (0.0, 1.0, 0.0)
    u = cross(t, a)
    n = math.sqrt(sum(c * c for c in u))
    u = [c / n for c in u]
    w = cross(t, u)
    V, F = [], []

    def ring(r, s):
        base = len(V)
        for k in range(segments):
            phi = 2 * math.pi * k / segments
            V.append(tuple(p + s * length * tc + r * (math.cos(phi) * uc + math.sin(phi) * wc)
                           for p, tc, uc, wc in zip(start, t, u, w)))
        return base

    outer = [ring(r_outer, i / rings) for i in range(rings + 1)]
    for i in range(rings):
        strip(F, outer[i], outer[i + 1], segments)
    if r_inner > 0:
        inner = [ring(r_inner, i / rings) for i in range(rings + 1)]
        for i in range(rings):
            strip(F, inner[i + 1], inner[i], segments)  # facing the bore
        strip(F, inner[0], outer[0], segments)          # start annulus, facing -t
        strip(F, outer[-1], inner[-1], segments)        # end annulus, facing +t
    else:
        for r0, sign in ((outer[0], -1), (outer[-1], 1)):
            c = len(V)
            s = 0.0 if sign < 0 else 1.0
            V.append(tuple(p + s * length * tc for p, tc in zip(start, t)))
            for k in range(segments):
                i, j = r0 + k, r0 + (k + 1) % segments
                F.append((c, j, i) if sign < 0 else (c, i, j))
    return V, F


def strip(F, r0, r1, segments):
    """Quads between two rings of `segments` vertices, outward for r0 -> r1 along the axis."""
    for k in range(segments):
        a, b = r0 + k, r0 + (k + 1) % segments
        c, d = r1 + (k + 1) % segments, r1 + k
        F += [(a, b, c), (a, c, d)]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def merge(*meshes):
    """One mesh from several (shells stay separate: a void is a shell oriented inward)."""
    V, F = [], []
    for v, f in meshes:
        base = len(V)
        V += v
        F += [(a + base, b + base, c + base) for a, b, c in f]
    return V, F


def inward(mesh):
    V, F = mesh
    return V, [(a, c, b) for a, b, c in F]


def write_stl(path, mesh, header=b"rodforge sample"):
    V, F = mesh
    with open(path, "wb") as f:
        f.write(header[:80].ljust(80, b" "))
        f.write(struct.pack("<I", len(F)))
        for t in F:
            f.write(struct.pack("<3f", 0.0, 0.0, 0.0))
            for i in t:
                f.write(struct.pack("<3f", *V[i]))
            f.write(b"\0\0")


def write_obj(path, parts):
    """parts: list of (name, mesh); each becomes an OBJ object, i.e. a part of the assembly."""
    with open(path, "w") as f:
        f.write("# rodforge sample geometry, written by make_geometry.py\n")
        base = 1
        for name, (V, F) in parts:
            f.write(f"o {name}\n")
            for v in V:
                f.write("v %.9g %.9g %.9g\n" % v)
            for a, b, c in F:
                f.write(f"f {a + base} {b + base} {c + base}\n")
            base += len(V)


def write_gltf(path, parts, markers):
    """glTF 2.0 (metres, +Y up is glTF's convention, but the coordinates are written as given: rodforge keeps
    the file's axes). parts: list of (name, mesh) as mesh nodes; markers: list of (name, (x, y, z),
    (qx, qy, qz, qw)) as empty nodes."""
    blob = bytearray()
    accessors, views, meshes, nodes = [], [], [], []
    for name, (V, F) in parts:
        pos_offset = len(blob)
        for v in V:
            blob += struct.pack("<3f", *v)
        idx_offset = len(blob)
        for t in F:
            blob += struct.pack("<3I", *t)
        views += [{"buffer": 0, "byteOffset": pos_offset, "byteLength": 12 * len(V), "target": 34962},
                  {"buffer": 0, "byteOffset": idx_offset, "byteLength": 12 * len(F), "target": 34963}]
        lo = [min(v[k] for v in V) for k in range(3)]
        hi = [max(v[k] for v in V) for k in range(3)]
        accessors += [{"bufferView": len(views) - 2, "componentType": 5126, "count": len(V), "type": "VEC3",
                       "min": lo, "max": hi},
                      {"bufferView": len(views) - 1, "componentType": 5125, "count": 3 * len(F), "type": "SCALAR"}]
        meshes.append({"name": name, "primitives": [{"attributes": {"POSITION": len(accessors) - 2},
                                                     "indices": len(accessors) - 1}]})
        nodes.append({"name": name, "mesh": len(meshes) - 1})
    for name, t, q in markers:
        nodes.append({"name": name, "translation": list(t), "rotation": list(q)})
    doc = {"asset": {"version": "2.0", "generator": "rodforge samples/meshgen.py"},
           "scene": 0, "scenes": [{"nodes": list(range(len(nodes)))}], "nodes": nodes, "meshes": meshes,
           "accessors": accessors, "bufferViews": views,
           "buffers": [{"byteLength": len(blob),
                        "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}]}
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def quat_from_z(axis):
    """Unit quaternion (x, y, z, w) turning +z onto `axis` (the joint axis of a marker)."""
    n = math.sqrt(sum(c * c for c in axis))
    a = [c / n for c in axis]
    c = a[2]
    if c < -0.999999:
        return (1.0, 0.0, 0.0, 0.0)
    v = cross((0.0, 0.0, 1.0), a)
    s = math.sqrt(2 * (1 + c))
    return (v[0] / s, v[1] / s, v[2] / s, s / 2)


def bar(p, q, width):
    """Square bar of side `width` from point p to point q (its centre of gravity at their midpoint)."""
    d = [b - a for a, b in zip(p, q)]
    length = math.sqrt(sum(c * c for c in d))
    t = [c / length for c in d]
    a = (0.0, 0.0, 1.0) if abs(t[2]) < 0.9 else (1.0, 0.0, 0.0)
    u = cross(t, a)
    n = math.sqrt(sum(c * c for c in u))
    u = [c / n for c in u]
    w = cross(t, u)
    h = width / 2
    V = [tuple(pc + s * length * tc + i * h * uc + j * h * wc for pc, tc, uc, wc in zip(p, t, u, w))
         for s in (0.0, 1.0) for i in (-1, 1) for j in (-1, 1)]
    # Corner order as in box(): index = 4 s + 2 i + j, with (t, u, w) right-handed like (x, y, z).
    _, F = box((1, 1, 1))
    return V, F


def prism(polygon, z0, z1):
    """A counter-clockwise plane polygon [(x, y), ...] extruded from z0 to z1 (centroid at the polygon's)."""
    n = len(polygon)
    V = [(x, y, z0) for x, y in polygon] + [(x, y, z1) for x, y in polygon]
    F = []
    for k in range(1, n - 1):  # caps (the polygon is convex)
        F.append((0, k + 1, k))
        F.append((n, n + k, n + k + 1))
    for k in range(n):
        a, b = k, (k + 1) % n
        F += [(a, b, n + b), (a, n + b, n + a)]
    return V, F
