-- rotate_about(angle, axis, pivot): about a world point.
local s = cube(4):rotate_about(90, {0, 0, 1}, {10, 0, 0})
expect(s):bounds({6, -10, 0}, {10, -6, 4}, 1e-9)
return s
