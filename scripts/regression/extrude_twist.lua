-- linear_extrude{twist =, slices =}: a twisted bar.
local s = square{size = {10, 4}, center = true}:linear_extrude{height = 30, twist = 90, slices = 20}
expect(s):manifold():genus(0)
return s
