-- polyhedron{points =, faces =}: a square pyramid, 1-based indices, a quad base.
local p = polyhedron{
  points = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}, {5, 5, 8}},
  faces = {{1, 4, 3, 2}, {1, 2, 5}, {2, 3, 5}, {3, 4, 5}, {4, 1, 5}},
}
expect(p):volume(100 * 8 / 3, 1e-9):triangles(6):genus(0)
return p
