-- expect() is chainable and counted by versor test (5 expectations).
local c = cube(10)
expect(c):volume(1000, 1e-6):area(600):bounds({0, 0, 0}, {10, 10, 10}, 1e-9):manifold():genus(0)
return c
