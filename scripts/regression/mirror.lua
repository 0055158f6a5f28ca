-- mirror: outward stays outward (the winding is reversed).
local s = cube{3, 2, 1}:translate(1, 0, 0):mirror{1, 0, 0}
expect(s):bounds({-4, 0, 0}, {-1, 2, 1}, 1e-9):volume(6, 1e-9):manifold()
return s
