-- 2D union (Clipper), extruded.
local u = square{size = {10, 10}} + circle{r = 5, fn = 32, center = {10, 5}}
return u:linear_extrude{height = 2}
