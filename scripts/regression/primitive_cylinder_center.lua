-- cylinder{..., center = true} and d =.
local c = cylinder{h = 10, d = 8, center = true, fn = 24}
expect(c):bounds({-4, -4, -5}, {4, 4, 5}, 1e-9)
return c
