-- offset{r = 2}: a square grown with round corners.
local o = offset{square{size = {10, 10}}, r = 2, fn = 32}
return o:linear_extrude{height = 1}
