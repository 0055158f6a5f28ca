-- Not a boolean model: the Lua API's own speed. One shape, 1,000,000
-- successive rotations merged into its record, the record read back.
-- Issue 5 asks for under 0.5 s whole-process.  bench/run build lua_rotations
local s = cube(10, true)
local axis = {1, 2, 3}
for _ = 1, 1000000 do s = s:rotate(0.001, axis) end
local t = s.transform
-- 1000 degrees about (1,2,3) is 280 degrees, read back as 80 about -(1,2,3)/sqrt(14)
assert(math.abs(t.angle - 80) < 1e-9 and math.abs(t.axis[1] + 1 / math.sqrt(14)) < 1e-12,
       "merged record drifted: " .. tostring(t))
print(string.format("angle %.12g about (%.6f, %.6f, %.6f)", t.angle, t.axis[1], t.axis[2], t.axis[3]))
return s
