-- s:subdivide{method = "loop"}: a smoother, closed solid, 4× the triangles.
local s = cube(10, true):subdivide{method = "loop", iterations = 2}
expect(s):triangles(12 * 16):manifold():genus(0)
return s
