-- multmatrix with a shear, as nested tables: no record can hold it.
local s = multmatrix({{1, 0.5, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}, cube(4))
expect(s):volume(64, 1e-9):bounds({0, 0, 0}, {6, 4, 4}, 1e-9)
return s
