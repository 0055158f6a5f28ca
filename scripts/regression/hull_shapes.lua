-- hull{shapes}: a capsule from two spheres.
local h = hull{sphere{r = 3, fn = 16}, sphere{r = 3, fn = 16}:translate(20, 0, 0)}
expect(h):genus(0):manifold()
return h
