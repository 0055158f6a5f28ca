-- scale in the shape's own frame, about its center.
local s = cube(2):scale(3, 1, 2)
expect(s):volume(8 * 6, 1e-9)
return s
