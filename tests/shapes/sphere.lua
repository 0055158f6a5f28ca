-- OpenSCAD's sphere tessellation: fn segments, (fn+1)/2 rings.
local s = sphere{r = 10, fn = 48}
assert(s:triangles() == 2 * 48 * 23 + 2 * 46, s:triangles())  -- bands + two fans
assert(s:is_manifold() and s:genus() == 0)
local b = s:bounds()
assert(math.abs(b.max[3] - 10 * math.cos(math.pi * 0.5 / 24)) < 1e-12)
return s:translate(0, 0, 10)
