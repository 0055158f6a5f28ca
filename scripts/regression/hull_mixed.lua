-- hull{shape, point}: a cube pulled to a point.
local h = hull{cube(4), {2, 2, 10}}
expect(h):volume(64 + 16 * 6 / 3, 1e-9)
return h
