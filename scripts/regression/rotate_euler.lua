-- rotate{x =, y =, z =}: OpenSCAD's order, about x, then y, then z.
local s = cube{4, 2, 1}:rotate{x = 90, y = 0, z = 90}
return s
