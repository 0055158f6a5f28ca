-- cylinder{h =, r =}: the volume of an n-gon prism.
local n, r, h = 40, 5, 12
local c = cylinder{h = h, r = r, fn = n}
expect(c):volume(0.5 * n * r * r * math.sin(2 * math.pi / n) * h, 1e-9):triangles(4 * n - 4)
return c
