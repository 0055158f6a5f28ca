-- cube(k): a cube of side k.
local c = cube(7)
expect(c):volume(343, 1e-9):bounds({0, 0, 0}, {7, 7, 7})
return c
