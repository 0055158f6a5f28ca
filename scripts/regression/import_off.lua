-- import of an OFF file with a quad face.
local p = import("data/pyramid.off")
expect(p):volume(64 * 6 / 3, 1e-9):triangles(6)
return p
