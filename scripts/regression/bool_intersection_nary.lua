-- intersection{...} of three cylinders along the axes (a Steinmetz solid).
local r, h = 5, 12
local z = cylinder{h = h, r = r, fn = 24, center = true}
local x = z:rotate(90, {0, 1, 0})
local y = z:rotate(90, {1, 0, 0})
local s = intersection{x, y, z}
expect(s):genus(0):bounds({-5, -5, -5}, {5, 5, 5}, 0.1)
return s
