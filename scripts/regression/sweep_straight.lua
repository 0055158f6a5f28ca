-- sweep along a straight line is linear_extrude, twist and scale included;
-- a profile with a hole gives a tube.
local profile = square{size = {6, 6}, center = true} - square{size = {2, 2}, center = true}
local path = {}
for k = 0, 16 do path[#path + 1] = {0, 0, 20 * k / 16} end
local s = sweep{profile = profile, path = path, twist = 90, scale = 0.5}
local e = profile:linear_extrude{height = 20, twist = 90, slices = 16, scale = 0.5}
expect(s):volume(e:volume(), 1e-9):genus(1):manifold()
return s
