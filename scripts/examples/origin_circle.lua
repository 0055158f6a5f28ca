-- The origin paper's object: a circle of radius 10, parallel to the x-y plane,
-- cut in 256 segments (step pi/128) and given a thickness so it can be printed.
-- It is turned 90° about z, then 90° about x. The record keeps one rotation:
-- 120° about (1, -1, 1)/√3, which takes the x axis onto the z axis.
--
--   versor scripts/examples/origin_circle.lua -o origin_circle.stl

local disc = circle{r = 10, fn = 256}:linear_extrude{height = 2, center = true}

local turned = disc:rotate(90, {0, 0, 1}):rotate(90, {1, 0, 0})

local t = turned.transform
print(t)
print(string.format("one rotation: %.6g° about (%.6f, %.6f, %.6f)", t.angle, t.axis[1], t.axis[2], t.axis[3]))

-- The same record, checked against the two rotations applied in sequence.
local first, second = quat.axis_angle(90, {0, 0, 1}), quat.axis_angle(90, {1, 0, 0})
local p = (second * first):rotate{1, 0, 0}
print(string.format("(1, 0, 0) goes to (%.6g, %.6g, %.6g)", p[1], p[2], p[3]))

return turned
