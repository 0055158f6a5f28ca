-- offset{r = -1}: shrunk.
local o = square{size = {10, 6}}:offset{r = -1, fn = 16}
expect(o):area(8 * 4, 1e-6)
return o:linear_extrude{height = 1}
