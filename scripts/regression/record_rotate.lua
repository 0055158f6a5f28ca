-- Object records: successive rotations merge into one angle and axis
-- (90° about z, then 90° about x: 120° about (1, -1, 1)/√3).
local s = cube{10, 4, 2}:rotate(90, {0, 0, 1}):rotate(90, {1, 0, 0})
local t = s.transform
assert(math.abs(t.angle - 120) < 1e-9, t.angle)
return s
