-- twist and scale together, with holes.
local ring = circle{r = 10, fn = 6} - circle{r = 5, fn = 6}
local s = ring:linear_extrude{height = 20, twist = -60, slices = 12, scale = 0.7}
expect(s):genus(1)
return s
