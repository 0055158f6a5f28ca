-- cylinder{r1 =, r2 = 0}: a cone with its apex shared.
local c = cylinder{h = 15, r1 = 6, r2 = 0, fn = 36}
expect(c):manifold():genus(0)
return c
