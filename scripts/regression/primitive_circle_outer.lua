-- circle{fit = "outer"}: the polygon around the circle (its edges touch it).
local c = circle{d = 10, fn = 8, fit = "outer"}
return c:linear_extrude{height = 1}
