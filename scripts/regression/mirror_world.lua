-- mirror(v, s), the world-frame form, of a chiral shape.
local l = polygon{points = {{0, 0}, {6, 0}, {6, 1}, {1, 1}, {1, 4}, {0, 4}}}:linear_extrude{height = 1}
return l + mirror({0, 1, 0}, l):translate(0, -1, 0)
