-- world-frame scale of a rotated shape: a shear, kept as a matrix node.
local s = scale({2, 1, 1}, cube(2):rotate(45, {0, 0, 1}))
expect(s):volume(16, 1e-9):manifold()
return s
