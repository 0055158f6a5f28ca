-- cylinder{r1 =, r2 =}: a frustum; positional cylinder(h, r1, r2).
local f = cylinder(10, 6, 3)
expect(f):manifold()
return f
