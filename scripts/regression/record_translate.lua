-- translate(x, y, z) and translate{x, y, z}: translations add.
local s = cube(2):translate(1, 2, 3):translate{10, 0, 0}
expect(s):bounds({11, 2, 3}, {13, 4, 5})
return s
