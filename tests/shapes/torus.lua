local t = torus{R = 20, r = 5, fn = 48}
local n = 48
local area = 0.5 * n * 25 * math.sin(2 * math.pi / n)
assert(math.abs(t:volume() - n * math.sin(2 * math.pi / n) * 20 * area) < 1e-9)
assert(t:genus() == 1)
return t
