-- defaults{fn =}: applies to what follows.
defaults{fn = 12}
local c = cylinder{h = 2, r = 5}
expect(c):triangles(4 * 12 - 4)
return c
