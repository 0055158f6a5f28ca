local c = cube{10, 20, 30}:with_center(5, 10, 15):rotate(90, {0, 0, 1}):rotate(90, {1, 0, 0})
assert(math.abs(c.transform.angle - 120) < 1e-12)
assert(math.abs(c:volume() - 6000) < 1e-9)
return c
