#!/usr/bin/env python3
"""Writes the repair corpus: broken meshes repair() must fix (this folder)
and meshes beyond repair (beyond/). Run from anywhere; files are rewritten.
Each name starts with what is broken; tests/meshops_test.cpp checks the
report field that the prefix names."""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def cube(s=10.0, o=(0.0, 0.0, 0.0)):
    v = [(o[0] + s * x, o[1] + s * y, o[2] + s * z)
         for z in (0, 1) for y in (0, 1) for x in (0, 1)]
    # corners: index = x + 2y + 4z; triangles counter-clockwise from outside
    f = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6),  # z = 0, z = 1
         (0, 1, 4), (1, 5, 4), (2, 6, 3), (3, 6, 7),  # y = 0, y = 1
         (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]  # x = 0, x = 1
    return v, f


def cylinder(n=8, r=5.0, h=10.0):
    v = [(r * math.cos(2 * math.pi * i / n), r * math.sin(2 * math.pi * i / n), z)
         for z in (0.0, h) for i in range(n)]
    f = []
    for i in range(n):
        j = (i + 1) % n
        f += [(i, j, n + j), (i, n + j, n + i)]
    bottom = [(0, i + 1, i) for i in range(1, n - 1)]
    top = [(n, n + i, n + i + 1) for i in range(1, n - 1)]
    return v, f + bottom, top


def flip(t):
    return (t[0], t[2], t[1])


def fmt(x):
    return repr(float(x))


def write_off(name, v, f):
    with open(os.path.join(HERE, name), "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(v), len(f)))
        for p in v:
            out.write(" ".join(fmt(c) for c in p) + "\n")
        for t in f:
            out.write("%d %s\n" % (len(t), " ".join(str(i) for i in t)))


def write_obj(name, v, f):
    with open(os.path.join(HERE, name), "w") as out:
        for p in v:
            out.write("v " + " ".join(fmt(c) for c in p) + "\n")
        for t in f:
            out.write("f " + " ".join(str(i + 1) for i in t) + "\n")


def write_stl_binary(name, v, f):
    with open(os.path.join(HERE, name), "wb") as out:
        out.write(b"versor repair corpus".ljust(80, b" "))
        out.write(struct.pack("<I", len(f)))
        for t in f:
            out.write(struct.pack("<3f", 0, 0, 0))
            for i in t:
                out.write(struct.pack("<3f", *v[i]))
            out.write(b"\0\0")


def write_stl_ascii(name, facets):
    with open(os.path.join(HERE, name), "w") as out:
        out.write("solid broken\n")
        for corners in facets:
            out.write(" facet normal 0 0 0\n  outer loop\n")
            for p in corners:
                out.write("   vertex %s\n" % " ".join("%.9g" % c for c in p))
            out.write("  endloop\n endfacet\n")
        out.write("endsolid broken\n")


def main():
    v, f = cube()
    write_off("flipped_one.off", v, [flip(t) if i == 3 else t for i, t in enumerate(f)])
    write_obj("flipped_five.obj", v, [flip(t) if i in (0, 4, 5, 8, 11) else t for i, t in enumerate(f)])
    write_off("flipped_inside_out.off", v, [flip(t) for t in f])
    write_off("duplicate_same.off", v, f + [f[2], f[7]])
    write_off("duplicate_opposite.off", v, f + [flip(f[5])])
    write_off("hole_triangle.off", v, f[:9] + f[10:])
    write_obj("hole_square.obj", v, f[:2] + f[4:])
    cv, cf, top = cylinder(8)
    write_off("hole_octagon.off", cv, cf)
    # Every facet with its own corners, each copy a float step away from the
    # others: a reader's bit-exact welding leaves it open.
    facets = []
    for k, t in enumerate(f):
        corners = []
        for j, i in enumerate(t):
            p = v[i]
            eps = 1e-6 * ((k + j) % 3)
            corners.append(tuple(c + eps for c in p))
        facets.append(corners)
    write_stl_ascii("unwelded_facets.stl", facets)
    # Each triangle with its own three vertices (bit-identical copies).
    sv, sf = [], []
    for t in f:
        sf.append(tuple(len(sv) + j for j in range(3)))
        sv += [v[i] for i in t]
    write_obj("unwelded_soup.obj", sv, sf)
    # Facets with a repeated corner (OFF and OBJ readers refuse those; STL
    # keeps them).
    write_stl_binary("degenerate_repeated.stl", v, f + [(0, 0, 5), (3, 7, 7)])
    # A cap: corner 8 at the middle of edge 1-5, one side split there and a
    # zero-area triangle (1, 5, 8) closing the other side.
    dv = v + [(10.0, 0.0, 5.0)]
    df = [t for i, t in enumerate(f) if i != 5]  # (1, 5, 4) split at 8
    df += [(1, 8, 4), (8, 5, 4), (1, 5, 8)]
    write_off("degenerate_cap.off", dv, df)
    # Flipped, missing and duplicated at once, in a binary STL.
    mf = [flip(t) if i == 1 else t for i, t in enumerate(f) if i != 6] + [f[9]]
    write_stl_binary("mixed_binary.stl", v, mf)
    # A hollow cube: the cavity given outward like the shell; it must face in.
    iv, inner = cube(4.0, (3.0, 3.0, 3.0))
    write_off("cavity_outward.off", v + iv, f + [tuple(i + 8 for i in t) for t in inner])

    # ---- beyond repair ----
    # Two cubes sharing one edge: four triangles on it.
    bv, bf = cube(10.0, (10.0, 10.0, 0.0))
    # the second cube's corner (10, 10, z) is the first cube's corner 7 or 3
    index = {p: i for i, p in enumerate(v)}
    merged_v = list(v)
    remap = []
    for p in bv:
        if p in index:
            remap.append(index[p])
        else:
            remap.append(len(merged_v))
            merged_v.append(p)
    write_off("beyond/nonmanifold_edge.off", merged_v, f + [tuple(remap[i] for i in t) for t in bf])
    # A sphere-like cylinder with one cap of 96 edges missing.
    hv, hf, _ = cylinder(96)
    write_off("beyond/large_hole.off", hv, hf)
    # Two overlapping closed cubes: every rule holds but they cross.
    ov, of = cube(10.0, (5.0, 5.0, 5.0))
    write_off("beyond/self_intersecting.off", v + ov, f + [tuple(i + 8 for i in t) for t in of])


if __name__ == "__main__":
    main()
