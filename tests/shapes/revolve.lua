-- The issue's figure: circle r = 5 at x = 20, 64 segments, revolved in 128.
local r = circle{r = 5, fn = 64}:translate(20, 0):rotate_extrude{fn = 128}
assert(math.abs(r:volume() - 9849.80) < 0.01, r:volume())
assert(r:genus() == 1)
return r
