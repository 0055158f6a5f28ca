#!/usr/bin/env python3
"""Writes the 3MF reader's corpus: packages Versor did not write (units,
components, transforms, per-object colour groups) and broken ones. Run from
anywhere; files are rewritten. tests/parts_test.cpp reads some of them and
the fuzz_3mf target runs over all of them."""
import os
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))

TYPES = ('<?xml version="1.0" encoding="UTF-8"?>\n'
         '<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">'
         '<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>'
         '<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>'
         '</Types>')
RELS = ('<?xml version="1.0" encoding="UTF-8"?>\n'
        '<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">'
        '<Relationship Target="/3D/3dmodel.model" Id="rel0" '
        'Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>')

# A unit tetrahedron, outward: (0,0,0) (1,0,0) (0,1,0) (0,0,1).
TETRA = ('<mesh><vertices>'
         '<vertex x="0" y="0" z="0"/><vertex x="1" y="0" z="0"/>'
         '<vertex x="0" y="1" z="0"/><vertex x="0" y="0" z="1"/>'
         '</vertices><triangles>'
         '<triangle v1="0" v2="2" v3="1"/><triangle v1="0" v2="1" v3="3"/>'
         '<triangle v1="0" v2="3" v3="2"/><triangle v1="1" v2="2" v3="3"/>'
         '</triangles></mesh>')


def model(body, unit="millimeter", extra_ns=""):
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<model unit="%s" xml:lang="en-US" '
            'xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"%s>%s</model>'
            % (unit, extra_ns, body))


def package(name, model_text):
    with zipfile.ZipFile(os.path.join(HERE, name), "w", zipfile.ZIP_DEFLATED) as z:
        for entry, text in (("[Content_Types].xml", TYPES), ("_rels/.rels", RELS),
                            ("3D/3dmodel.model", model_text)):
            info = zipfile.ZipInfo(entry, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, text)


def main():
    # In inches; a components object placing the tetrahedron turned 90°
    # about z and moved, then a build item moving it again; colour from an
    # m:colorgroup.
    package("components_inch.3mf", model(
        '<resources>'
        '<m:colorgroup id="1"><m:color color="#00FF00"/></m:colorgroup>'
        '<object id="2" type="model" name="tetra" pid="1" pindex="0">' + TETRA + '</object>'
        '<object id="3" type="model" name="assembly"><components>'
        '<component objectid="2" transform="0 1 0 -1 0 0 0 0 1 10 20 30"/>'
        '</components></object>'
        '</resources><build><item objectid="3" transform="1 0 0 0 1 0 0 0 1 0 0 1"/></build>',
        unit="inch",
        extra_ns=' xmlns:m="http://schemas.microsoft.com/3dmanufacturing/material/2015/02"'))
    package("nan_vertex.3mf", model(
        '<resources><object id="1" type="model">' + TETRA.replace('x="1"', 'x="nan"') +
        '</object></resources><build><item objectid="1"/></build>'))
    package("bad_index.3mf", model(
        '<resources><object id="1" type="model">' + TETRA.replace('v3="3"/></triangles>', 'v3="9"/></triangles>') +
        '</object></resources><build><item objectid="1"/></build>'))
    package("no_triangles.3mf", model(
        '<resources><object id="1" type="model"><mesh><vertices><vertex x="0" y="0" z="0"/>'
        '</vertices><triangles></triangles></mesh></object></resources>'
        '<build><item objectid="1"/></build>'))
    package("missing_object.3mf", model(
        '<resources></resources><build><item objectid="7"/></build>'))
    # "Billion laughs": 31 objects, each placing the next twice, over a
    # tetrahedron: 2^31 placements from about a kilobyte.
    laughs = '<object id="1" type="model">' + TETRA + '</object>'
    for i in range(2, 33):
        laughs += ('<object id="%d" type="model"><components>'
                   '<component objectid="%d"/><component objectid="%d" '
                   'transform="1 0 0 0 1 0 0 0 1 2 0 0"/></components></object>' % (i, i - 1, i - 1))
    package("laughs.3mf", model('<resources>' + laughs + '</resources>'
                                '<build><item objectid="32"/></build>'))
    with open(os.path.join(HERE, "components_inch.3mf"), "rb") as f:
        whole = f.read()
    with open(os.path.join(HERE, "truncated.3mf"), "wb") as f:
        f.write(whole[: len(whole) // 2])


if __name__ == "__main__":
    main()
