-- circle{center = {x, y}}: the record starts at the center.
local c = circle{r = 3, fn = 16, center = {10, 5}}
expect(c):bounds({7, 5 - 3, 0}, {13, 5 + 3, 0}, 0.1)
return c:linear_extrude{height = 3}
