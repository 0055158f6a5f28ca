-- scale after a rotation: still in the shape's own frame (a record step).
local s = cube{4, 2, 1}:rotate(30, {0, 0, 1}):scale(2, 1, 1)
expect(s):volume(16, 1e-9)
return s
