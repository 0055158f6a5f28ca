#!/usr/bin/env python3
"""Writes the seeds of the 3MF model-XML fuzz target (fuzz_3mf_xml) into
tests/fuzz/corpus/3mf_xml: the 3D/3dmodel.model of every package in
tests/data/3mf, and two models written here (coloured parts placed by
transforms; an object made of components). Deterministic; run from
anywhere and review the diff."""
import glob
import os
import sys
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus", "3mf_xml")
PACKAGES = os.path.join(HERE, "..", "data", "3mf")

sys.dont_write_bytecode = True
sys.path.insert(0, PACKAGES)
from make_3mf_corpus import TETRA, model  # noqa: E402  (the packages' own pieces)

WRITTEN = {
    "coloured_parts.model": model(
        '<resources><basematerials id="1">'
        '<base name="red" displaycolor="#FF0000FF"/><base name="glass" displaycolor="#00FF0080"/>'
        '</basematerials>'
        '<object id="2" type="model" name="a" pid="1" pindex="0">' + TETRA + '</object>'
        '<object id="3" type="model" name="b" pid="1" pindex="1">' + TETRA + '</object>'
        '</resources><build><item objectid="2"/>'
        '<item objectid="3" transform="2 0 0 0 1 0 0 0 1 5 0 0"/></build>'),
    "components.model": model(
        '<resources><object id="1" type="model">' + TETRA + '</object>'
        '<object id="2" type="model"><components><component objectid="1"/>'
        '<component objectid="1" transform="1 0 0 0 1 0 0 0 1 0 0 3"/></components></object>'
        '</resources><build><item objectid="2" transform="0 1 0 -1 0 0 0 0 1 0 0 0"/></build>'),
}


def main():
    os.makedirs(OUT, exist_ok=True)
    for path in sorted(glob.glob(os.path.join(PACKAGES, "*.3mf"))):
        try:
            xml = zipfile.ZipFile(path).read("3D/3dmodel.model")
        except (zipfile.BadZipFile, KeyError):
            continue  # (a broken package: nothing to extract)
        stem = os.path.splitext(os.path.basename(path))[0]
        with open(os.path.join(OUT, stem + ".model"), "wb") as f:
            f.write(xml)
    for name, text in WRITTEN.items():
        with open(os.path.join(OUT, name), "w", encoding="utf-8", newline="\n") as f:
            f.write(text)


if __name__ == "__main__":
    main()
