-- 16 overlapping spheres in a 4x4 plane: with --engine cgal its STL once
-- held 24 slivers whose normal admesh had to fix (issue 16).
local parts = {}
for i = 0, 15 do
  parts[#parts + 1] = sphere{r = 10, fn = 32}:translate(15 * (i % 4), 15 * (i // 4), 0)
end
local u = union(parts)
local one = sphere{r = 10, fn = 32}:volume()
assert(u:is_manifold() and u:genus() == 9, "a 4x4 ring of spheres has 9 holes")
assert(u:volume() > 8 * one and u:volume() < 16 * one)
return u
