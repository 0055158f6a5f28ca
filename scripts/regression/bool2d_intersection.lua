-- 2D intersection: a lens.
local l = circle{r = 10, fn = 64} * circle{r = 10, fn = 64, center = {12, 0}}
return l:linear_extrude{height = 1}
