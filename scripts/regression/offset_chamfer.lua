-- offset{delta =, chamfer = true}: corners cut.
local o = offset{polygon{points = {{0, 0}, {10, 0}, {0, 10}}}, delta = 1, chamfer = true}
return o:linear_extrude{height = 1}
