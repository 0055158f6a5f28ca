-- cube{size =} at the origin: 10 × 20 × 30.
local c = cube{size = {10, 20, 30}}
expect(c):volume(6000, 1e-9):area(2 * (200 + 300 + 600), 1e-9):bounds({0, 0, 0}, {10, 20, 30}):triangles(12):genus(0)
return c
