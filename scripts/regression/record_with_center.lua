-- with_center moves the record's center, not the shape; rotate then spins about it.
local s = cube(2):with_center(1, 1, 1):rotate(45, {0, 0, 1})
expect(s):bounds({1 - math.sqrt(2), 1 - math.sqrt(2), 0}, {1 + math.sqrt(2), 1 + math.sqrt(2), 2}, 1e-9)
return s
