-- linear_extrude{scale = k}: a frustum of a square pyramid.
local s = square{size = {10, 10}, center = true}:linear_extrude{height = 6, scale = 0.5}
-- (h/3)(A1 + A2 + sqrt(A1 A2)) with A1 = 100, A2 = 25.
expect(s):volume(6 / 3 * (100 + 25 + 50), 1e-9)
return s
