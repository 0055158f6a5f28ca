-- import of an OBJ with quads, v/t/n corners and negative indices.
local b = import("data/block.obj")
expect(b):volume(48, 1e-9):triangles(12):bounds({0, 0, 0}, {6, 4, 2})
return b
