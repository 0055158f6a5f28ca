-- minkowski{cube, sphere}: a rounded box.
local m = minkowski{cube{10, 6, 2}, sphere{r = 1, fn = 12}}
expect(m):genus(0):manifold()
return m
