#!/usr/bin/python3
"""Writes the sample hull meshes of cases/meshes/ and the STL fuzzer's seeds.

    /usr/bin/python3 scripts/make_meshes.py            # both, from the repository root

cases/meshes/box-hull.stl: a 1.0 x 0.6 x 0.4 m box about the origin (ASCII, 12 triangles);
cases/meshes/sphere.stl: a 0.3 m sphere about the origin, an icosahedron subdivided twice
(binary, 320 triangles). Outward normals (corners counter-clockwise seen from outside), metres.
tests/fuzz/corpus/fuzz_stl_reader/: small valid and invalid files (a few hundred bytes each).
"""
import math
import os
import struct

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def facing(a, b, c, out):
    """Triangle abc ordered so that its normal points along out."""
    return (a, c, b) if dot(cross(sub(b, a), sub(c, a)), out) < 0 else (a, b, c)


def box(lo, hi):
    """The box [lo, hi]: two triangles a face, outward."""
    def corner(n):
        return [hi[d] if n >> d & 1 else lo[d] for d in range(3)]
    tris = []
    for d in range(3):
        for side in (0, 1):
            e, f, fixed = (d + 1) % 3, (d + 2) % 3, side << d
            q = [corner(fixed), corner(fixed | 1 << e), corner(fixed | 1 << e | 1 << f), corner(fixed | 1 << f)]
            out = [0, 0, 0]
            out[d] = 1 if side else -1
            tris += [facing(q[0], q[1], q[2], out), facing(q[0], q[2], q[3], out)]
    return tris


def icosphere(levels, radius):
    """An icosahedron subdivided `levels` times, corners on the sphere of `radius`."""
    g = (1 + math.sqrt(5)) / 2
    v = [[-1, g, 0], [1, g, 0], [-1, -g, 0], [1, -g, 0], [0, -1, g], [0, 1, g],
         [0, -1, -g], [0, 1, -g], [g, 0, -1], [g, 0, 1], [-g, 0, -1], [-g, 0, 1]]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
         (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
         (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]

    def unit(p):
        n = math.sqrt(dot(p, p))
        return [x / n for x in p]
    v = [unit(p) for p in v]
    for _ in range(levels):
        middle = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                v.append(unit([v[a][i] + v[b][i] for i in range(3)]))
                middle[key] = len(v) - 1
            return middle[key]
        nf = []
        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    tris = []
    for t in f:
        p = [[radius * x for x in v[n]] for n in t]
        tris.append(facing(p[0], p[1], p[2], [p[0][i] + p[1][i] + p[2][i] for i in range(3)]))
    return tris


def binary(tris, header=b"flotsam sample mesh"):
    out = header.ljust(80, b" ")[:80] + struct.pack("<I", len(tris))
    for t in tris:
        out += struct.pack("<3f", 0, 0, 0)  # the normal: readers take it from the corners
        for p in t:
            out += struct.pack("<3f", *p)
        out += b"\0\0"
    return out


def ascii(tris, name="mesh"):
    lines = ["solid " + name]
    for t in tris:
        n = cross(sub(t[1], t[0]), sub(t[2], t[0]))
        length = math.sqrt(dot(n, n))
        lines.append("  facet normal %.9g %.9g %.9g" % tuple(x / length for x in n))
        lines.append("    outer loop")
        lines += ["      vertex %.9g %.9g %.9g" % tuple(p) for p in t]
        lines += ["    endloop", "  endfacet"]
    return ("\n".join(lines + ["endsolid " + name]) + "\n").encode()


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)
    print("%s: %d bytes" % (os.path.relpath(path, ROOT), len(data)))


def main():
    meshes = os.path.join(ROOT, "cases", "meshes")
    write(os.path.join(meshes, "box-hull.stl"), ascii(box([-0.5, -0.3, -0.2], [0.5, 0.3, 0.2]), "box_hull"))
    write(os.path.join(meshes, "sphere.stl"), binary(icosphere(2, 0.15)))

    seeds = os.path.join(ROOT, "tests", "fuzz", "corpus", "fuzz_stl_reader")
    cube = box([0, 0, 0], [1, 1, 1])
    tetra = [facing(*t, out=[sum(p[i] for p in t) - 0.75 for i in range(3)]) for t in
             [([0, 0, 0], [1, 0, 0], [0, 1, 0]), ([0, 0, 0], [1, 0, 0], [0, 0, 1]),
              ([0, 0, 0], [0, 1, 0], [0, 0, 1]), ([1, 0, 0], [0, 1, 0], [0, 0, 1])]]
    write(os.path.join(seeds, "cube-ascii.stl"), ascii(cube, "cube"))
    write(os.path.join(seeds, "cube-binary.stl"), binary(cube))
    write(os.path.join(seeds, "cube-binary-solid-header.stl"), binary(cube, b"solid cube (binary)"))
    write(os.path.join(seeds, "tetrahedron-ascii.stl"), ascii(tetra, "tetra"))
    write(os.path.join(seeds, "tetrahedron-inward-binary.stl"), binary([(t[0], t[2], t[1]) for t in tetra]))
    write(os.path.join(seeds, "icosahedron-binary.stl"), binary(icosphere(0, 1.0)))
    write(os.path.join(seeds, "two-cubes-ascii.stl"), ascii(cube, "a") + ascii(box([2, 0, 0], [3, 1, 1]), "b"))
    write(os.path.join(seeds, "open-cube-binary.stl"), binary(cube[:-1]))
    write(os.path.join(seeds, "truncated-binary.stl"), binary(cube)[:-20])
    write(os.path.join(seeds, "degenerate-ascii.stl"), ascii(tetra).replace(b"vertex 1 0 0", b"vertex 0 0 0", 1))
    write(os.path.join(seeds, "garbage.txt"), b"not a mesh at all\n" * 6)


if __name__ == "__main__":
    main()
