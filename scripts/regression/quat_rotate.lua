-- s:rotate(quat): a rotation built from quaternions.
local q = quat.axis_angle(90, {1, 0, 0}) * quat.axis_angle(90, {0, 0, 1})
local s = cube{6, 2, 1}:rotate(q)
return s
