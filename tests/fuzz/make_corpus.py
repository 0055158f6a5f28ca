#!/usr/bin/env python3
"""Writes the reader test corpus under tests/data/ (deterministic bytes).

    python3 tests/fuzz/make_corpus.py        # from the repository root

  broken/           every file must be refused with a one-line Format error
                    naming the line or byte (tests/formats_test.cpp, Corpus.*)
  good/             small valid files with known geometry
  parses_but_open/  valid syntax, bad topology: readers accept them, the
                    import layer judges them

The files are committed; rerun this script only to change the corpus and
review the diff. Each file stays under 4 KiB.
"""
import os
import struct

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")

# Unit cube, corner i at (bit0, bit1, bit2); outward counter-clockwise quads.
CUBE_V = [(i & 1, (i >> 1) & 1, (i >> 2) & 1) for i in range(8)]
CUBE_QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
CUBE_TRIS = [t for q in CUBE_QUADS for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]
TETRA_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_TRIS = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def facets(vertices, tris):
    return [[vertices[i] for i in t] for t in tris]


def stl_binary(fs, header=b"Versor test corpus", count=None):
    out = header.ljust(80, b"\0")[:80]
    out += struct.pack("<I", len(fs) if count is None else count)
    for f in fs:
        out += struct.pack("<3f", 0, 0, 0)
        for p in f:
            out += struct.pack("<3f", *p)
        out += b"\0\0"
    return out


def num(v):
    return repr(float(v)) if isinstance(v, float) else str(v)


def stl_ascii(fs, eol="\n"):
    lines = ["solid corpus"]
    for f in fs:
        lines += ["  facet normal 0 0 0", "    outer loop"]
        lines += ["      vertex %s %s %s" % tuple(num(c) for c in p) for p in f]
        lines += ["    endloop", "  endfacet"]
    lines.append("endsolid corpus")
    return (eol.join(lines) + eol).encode()


def off(vertices, faces, header="OFF"):
    # Six decimals, as most exporters write them.
    lines = [header, "%d %d 0" % (len(vertices), len(faces))]
    lines += ["%.6f %.6f %.6f" % tuple(v) for v in vertices]
    lines += ["%d %s" % (len(f), " ".join(map(str, f))) for f in faces]
    return ("\n".join(lines) + "\n").encode()


def obj(vertices, faces):
    lines = ["v %s %s %s" % tuple(num(c) for c in v) for v in vertices]
    lines += ["f " + " ".join(str(i + 1) for i in f) for f in faces]
    return ("\n".join(lines) + "\n").encode()


def random_bytes(n, seed):
    # A fixed linear congruential generator, so the bytes never depend on
    # Python's version.
    out = bytearray()
    x = seed
    for _ in range(n):
        x = (x * 6364136223846793005 + 1442695040888963407) % 2**64
        out.append(x >> 56)
    return bytes(out)


def write(folder, name, data):
    assert len(data) < 4096, name
    path = os.path.join(ROOT, folder, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


# ---- good ----------------------------------------------------------------------

L = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]  # area 3, concave at (1, 1)
L_V = [(x, y, 0) for x, y in L] + [(x, y, 1) for x, y in L]
# Caps start at (2, 1), so a fan from the first corner would leave the L.
L_FACES = [(2, 1, 0, 5, 4, 3), (8, 9, 10, 11, 6, 7)] + [
    (i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6) for i in range(6)]

cube = facets(CUBE_V, CUBE_TRIS)
write("good", "cube_binary.stl", stl_binary(cube))
write("good", "cube_solid_header.stl",
      stl_binary(cube, b"solid cube: a binary file whose header starts with solid"))
write("good", "cube_ascii.stl", stl_ascii(cube))
write("good", "tetra_crlf.stl", b"  \r\n" + stl_ascii(facets(TETRA_V, TETRA_TRIS), "\r\n"))
write("good", "l_prism.off", (
    "# An L-shaped prism: area 3, height 1, volume 3, surface 14.\n"
    "COFF\n"
    "\n"
    "# vertices faces edges\n"
    "12 8 0\n"
    + "".join("%d %d %d 255 128 0 255  # corner %d\n" % (v + (i,)) for i, v in enumerate(L_V))
    + "\n"
    + "".join("%d %s 0.5 0.5 0.5\n" % (len(f), " ".join(map(str, f))) for f in L_FACES)
).encode())
write("good", "tetra_counts_on_header.off",
      b"OFF 4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
write("good", "cube_quads.obj", (
    "# A unit cube in quads, with every face-corner form and relative indices.\n"
    "mtllib cube.mtl\n"
    "o cube\n"
    + "".join("v %d %d %d\n" % v for v in CUBE_V)
    + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 -1\n"
    "g sides\n"
    "usemtl grey\n"
    "s off\n"
    "f 1/1/1 3/2/1 4/3/1 2/4/1\n"
    "f -4 -3 -1 -2\n"
    "f 1//1 2//1 6//1 5//1\n"
    "f 3/1 7/2 8/3 4/4\n"
    "f -8/1 -4/2 -2/3 -6/4\n"
    "f 2 4 8 6\n"
    "l 1 2\n"
    "curv 0 1 1 2\n"
).encode())
write("good", "l_prism.obj", (
    "".join("v %d %d %d\n" % v for v in L_V)
    + "".join("f %s\n" % " ".join(str(i - 12) for i in f) for f in L_FACES)
).encode())

# ---- parses but open -------------------------------------------------------------

write("parses_but_open", "open_box.off", off(CUBE_V, CUBE_QUADS[:1] + CUBE_QUADS[2:]))
write("parses_but_open", "nonmanifold_edge.obj",
      obj([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1)],
          [(0, 1, 2), (1, 0, 3), (0, 1, 4)]))
write("parses_but_open", "flipped_face.stl",
      stl_ascii(facets(TETRA_V, TETRA_TRIS[:3] + [(1, 3, 2)])))

# ---- broken ----------------------------------------------------------------------

good_stl = stl_binary(cube)
nan = struct.pack("<f", float("nan"))
inf = struct.pack("<f", float("-inf"))
broken = {
    # binary STL
    "stl_empty.stl": b"",
    "stl_short_header.stl": b"Versor: fifty bytes, no count".ljust(50, b"\0"),
    "stl_truncated.stl": good_stl[:84 + 50 * 5 + 20],
    "stl_count_larger_than_file.stl": good_stl[:80] + struct.pack("<I", 20) + good_stl[84:],
    "stl_count_huge.stl": good_stl[:80] + struct.pack("<I", 0xFFFFFFFF) + b"\0" * 16,
    "stl_count_smaller_than_file.stl": good_stl[:80] + struct.pack("<I", 3) + good_stl[84:],
    "stl_zero_triangles.stl": good_stl[:80] + struct.pack("<I", 0),
    "stl_nan.stl": good_stl[:84 + 50 * 4 + 12 + 4] + nan + good_stl[84 + 50 * 4 + 12 + 8:],
    "stl_inf.stl": good_stl[:84 + 50 * 11 + 44] + inf + good_stl[84 + 50 * 11 + 48:],
    "stl_random.stl": b"\x01" + random_bytes(999, 1),
    "stl_solid_header_wrong_size.stl":
        stl_binary(cube, b"solid but binary, one byte short")[:-1],
    # ASCII STL
    "stla_only_solid.stl": b"solid nothing\n",
    "stla_missing_endloop.stl": stl_ascii(cube).replace(b"    endloop\n", b"", 1),
    "stla_two_vertices.stl": b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                             b"vertex 1 0 0\nendloop\nendfacet\nendsolid t\n",
    "stla_four_vertices.stl": b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                              b"vertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\n"
                              b"endsolid t\n",
    "stla_text_for_number.stl": stl_ascii(cube).replace(b"vertex 1 0 0", b"vertex 1 zero 0", 1),
    "stla_nan.stl": stl_ascii(cube).replace(b"vertex 1 1 1", b"vertex 1 nan 1", 1),
    "stla_inf.stl": stl_ascii(cube).replace(b"vertex 0 0 0", b"vertex -inf 0 0", 1),
    "stla_float_overflow.stl": stl_ascii(cube).replace(b"vertex 0 1 0", b"vertex 0 1e39 0", 1),
    "stla_truncated.stl": stl_ascii(cube)[:700],
    "stla_missing_normal.stl": b"solid t\nfacet\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                               b"vertex 0 1 0\nendloop\nendfacet\nendsolid t\n",
    "stla_garbage_after_endsolid.stl": stl_ascii(cube) + b"trailing words\n",
    "stla_no_facets.stl": b"solid empty\nendsolid empty\n",
    # OFF
    "off_empty.off": b"",
    "off_comments_only.off": b"# nothing here\n\n   # still nothing\n",
    "off_wrong_header.off": b"OFX\n4 4 0\n" + off(TETRA_V, TETRA_TRIS).split(b"\n", 2)[2],
    "off_missing_counts.off": b"OFF\n",
    "off_bad_count.off": b"OFF\nfour 4 0\n",
    "off_huge_counts.off": b"OFF\n4294967295 4294967295 0\n0 0 0\n",
    "off_more_vertices_than_bytes.off": b"OFF\n400 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
    "off_fewer_vertices.off": b"OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
    "off_fewer_faces.off": off(TETRA_V, TETRA_TRIS).replace(b"4 4 0", b"4 6 0"),
    "off_face_two_vertices.off": off(TETRA_V, TETRA_TRIS[:3] + [(1, 2)]),
    "off_repeated_index.off": off(TETRA_V, TETRA_TRIS[:3] + [(1, 2, 1)]),
    "off_index_out_of_range.off": off(TETRA_V, TETRA_TRIS[:3] + [(1, 2, 4)]),
    "off_negative_index.off": off(TETRA_V, TETRA_TRIS[:3] + [(1, 2, -1)]),
    "off_face_missing_index.off": off(TETRA_V, TETRA_TRIS).replace(b"3 1 2 3", b"4 1 2 3"),
    "off_nan.off": off(TETRA_V, TETRA_TRIS).replace(b"1.000000 0.000000 0.000000", b"1 nan 0", 1),
    "off_inf.off": off(TETRA_V, TETRA_TRIS).replace(b"0.000000 0.000000 1.000000", b"0 0 inf", 1),
    "off_text_coordinate.off": off(TETRA_V, TETRA_TRIS).replace(b"0.000000 1.000000 0.000000", b"0 one 0", 1),
    "off_two_coordinates.off": off(TETRA_V, TETRA_TRIS).replace(b"0.000000 1.000000 0.000000", b"0 1", 1),
    "off_trailing_content.off": off(TETRA_V, TETRA_TRIS) + b"3 0 1 2\n",
    "off_self_crossing_quad.off": b"OFF\n4 1 0\n0 0 0\n3 1 0\n3 0 0\n0 2 0\n4 0 1 2 3\n",
    "off_flat_quad.off": b"OFF\n4 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n4 0 1 2 3\n",
    "off_no_faces.off": b"OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n",
    "off_random.off": random_bytes(1000, 2),
    # OBJ
    "obj_empty.obj": b"",
    "obj_comments_only.obj": b"# just a comment\n\n",
    "obj_no_faces.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\n",
    "obj_index_zero.obj": obj(TETRA_V, []) + b"f 0 1 2\n",
    "obj_index_out_of_range.obj": obj(TETRA_V, []) + b"f 1 2 5\n",
    "obj_negative_past_start.obj": obj(TETRA_V, []) + b"f -1 -2 -5\n",
    "obj_forward_reference.obj": b"v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n",
    "obj_face_two_vertices.obj": obj(TETRA_V, []) + b"f 1 2\n",
    "obj_repeated_index.obj": obj(TETRA_V, []) + b"f 1 2 -4\n",
    "obj_nan.obj": obj(TETRA_V, TETRA_TRIS).replace(b"v 0 1 0", b"v 0 NaN 0"),
    "obj_inf.obj": obj(TETRA_V, TETRA_TRIS).replace(b"v 0 0 1", b"v 0 0 -Infinity"),
    "obj_bad_corner.obj": obj(TETRA_V, []) + b"f 1/1/1/1 2 3\n",
    "obj_text_index.obj": obj(TETRA_V, []) + b"f one two three\n",
    "obj_vertex_two_coordinates.obj": b"v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
    "obj_huge_index.obj": obj(TETRA_V, []) + b"f 1 2 99999999999999999999\n",
    "obj_random.obj": random_bytes(1000, 3),
}
for name, data in broken.items():
    write("broken", name, data)
print("wrote %d broken files" % len(broken))
