-- sphere{r =, fn =}: OpenSCAD's tessellation, fn segments and (fn+1)/2 rings.
local s = sphere{r = 10, fn = 32}
expect(s):manifold():genus(0):bounds({-10, -10, -10}, {10, 10, 10}, 0.1)
return s
