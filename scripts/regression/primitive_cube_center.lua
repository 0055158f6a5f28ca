-- cube{..., center = true}: centered on the origin.
local c = cube{size = {4, 6, 8}, center = true}
expect(c):bounds({-2, -3, -4}, {2, 3, 4}):volume(192, 1e-9)
return c
