-- s:smooth{}: Taubin smoothing keeps the volume (keep_volume = true).
local s = cube(10, true):subdivide{method = "loop", iterations = 1}:smooth{iterations = 3}
expect(s):manifold()
return s
