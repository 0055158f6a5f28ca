-- hull{points}: a tetrahedron, exactly.
local h = hull{{0, 0, 0}, {6, 0, 0}, {0, 6, 0}, {0, 0, 6}}
expect(h):volume(36, 1e-9):triangles(4)
return h
