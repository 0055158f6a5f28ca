-- rotate_extrude of a profile touching the axis: points on it are shared.
local s = polygon{points = {{0, 0}, {6, 0}, {4, 5}, {0, 8}}}:rotate_extrude{fn = 32}
expect(s):genus(0):manifold()
return s
