-- A hexagonal prism with a hexagonal cone on top, turned about a slanted
-- axis: a three-line script whose STL once had 5 normals for admesh to fix.
local r, h = 5, 10
local prism = cylinder{h = h, r = r, fn = 6}
local cone = cylinder{h = h, r1 = r, r2 = 0, fn = 6}:translate(0, 0, h)
local s = (prism + cone):rotate(37, {1, 2, 0})
local hexagon = 3 * math.sqrt(3) / 2 * r * r
local expected = hexagon * h + hexagon * h / 3
assert(math.abs(s:volume() - expected) < 1e-6 * expected, s:volume())
assert(s:is_manifold() and s:genus() == 0)
return s
