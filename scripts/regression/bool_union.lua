-- a + b: two overlapping cubes; inclusion-exclusion.
local u = cube(10) + cube(10):translate(5, 5, 5)
expect(u):volume(2000 - 125, 1e-9):genus(0)
return u
