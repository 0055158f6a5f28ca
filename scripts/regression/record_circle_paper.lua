-- The origin paper's circle, turned about z then x, at a low resolution.
local disc = circle{r = 10, fn = 24}:linear_extrude{height = 2, center = true}
return disc:rotate(90, {0, 0, 1}):rotate(90, {1, 0, 0})
