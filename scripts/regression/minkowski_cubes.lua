-- minkowski of two boxes is a box with the sizes added.
local m = minkowski{cube{3, 4, 5}, cube{1, 2, 3}, }
expect(m):volume(4 * 6 * 8, 1e-9):bounds({0, 0, 0}, {4, 6, 8})
return m
