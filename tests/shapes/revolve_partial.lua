-- A 270° sweep of a square touching the axis: caps at both ends.
local r = square{4, 3}:rotate_extrude{angle = 270, fn = 40}
assert(r:is_manifold() and r:genus() == 0)
return r
