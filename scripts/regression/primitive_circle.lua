-- circle{r =, fn =} extruded: an n-gon prism.
local n = 30
local c = circle{r = 8, fn = n}
expect(c):area(0.5 * n * 64 * math.sin(2 * math.pi / n), 1e-9)
return c:linear_extrude{height = 2}
