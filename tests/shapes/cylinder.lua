local c = cylinder{h = 20, r1 = 8, r2 = 3, fn = 40, center = true}
local n, h = 40, 20
local function ngon(r) return 0.5 * n * r * r * math.sin(2 * math.pi / n) end
local a1, a2 = ngon(8), ngon(3)
assert(math.abs(c:volume() - h / 3 * (a1 + a2 + math.sqrt(a1 * a2))) < 1e-9, c:volume())
assert(c:genus() == 0)
return c
