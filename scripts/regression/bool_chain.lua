-- Chained booleans stay exact: (a - b) + c - d.
local s = (cube(10) - cube(4):translate(3, 3, 8)) + cube{2, 2, 12}:translate(4, 4, 0) - cube{12, 1, 1}:translate(-1, 0.5, 0.5)
expect(s):manifold()
return s
