-- linear_extrude{center = true}: from -h/2 to h/2.
local s = circle{r = 5, fn = 24}:linear_extrude{height = 10, center = true}
expect(s):bounds({-5, -5, -5}, {5, 5, 5}, 0.2)
return s
