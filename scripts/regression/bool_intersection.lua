-- a * b: the common part of two cubes.
local i = cube(10) * cube(10):translate(4, 5, 6)
expect(i):volume(6 * 5 * 4, 1e-9):bounds({4, 5, 6}, {10, 10, 10})
return i
