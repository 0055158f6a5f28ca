-- An apex at the bottom (r1 = 0) and one at the top (r2 = 0).
local down = cylinder{h = 12, r1 = 0, r2 = 6, fn = 32}
local up = cylinder{h = 12, r1 = 6, r2 = 0, fn = 32}
assert(math.abs(down:volume() - up:volume()) < 1e-9)
assert(down:bounds().min[3] == 0 and down:bounds().max[3] == 12)
return down
