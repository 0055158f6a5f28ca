-- The prism and the cone turned first, then the cone moved onto the prism's
-- turned top: their common hexagon lies on no grid plane, and the union is
-- the turned solid, of the same volume.
local r, h = 5, 10
local a = math.rad(13)
local prism = cylinder{h = h, r = r, fn = 6}:rotate(13, {1, 0, 0})
local cone = cylinder{h = h, r1 = r, r2 = 0, fn = 6}:rotate(13, {1, 0, 0})
local s = prism + cone:translate(0, -h * math.sin(a), h * math.cos(a))
local hexagon = 3 * math.sqrt(3) / 2 * r * r
local expected = hexagon * h * 4 / 3
assert(math.abs(s:volume() - expected) < 1e-6 * expected, s:volume())
-- The turned hexagons differ by rounding: the exact union keeps a seam of
-- slivers between them (its genus is not 0). Rounded to float the seam's
-- two sheets fall onto one another, and export removes them: the STL holds
-- the solid of genus 0, with no sliver whose normal a reader gets wrong.
return s
