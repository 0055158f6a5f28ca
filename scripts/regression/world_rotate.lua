-- OpenSCAD's world-frame rotate(angle, axis, s): about the world origin.
local s = rotate(90, {0, 0, 1}, cube{3, 1, 1}:translate(2, 0, 0))
expect(s):bounds({-1, 2, 0}, {0, 5, 1}, 1e-9)
return s
