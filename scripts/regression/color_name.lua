-- color and name do not change the geometry.
local s = cube(3):color("tomato"):name("block")
expect(s):volume(27, 1e-9)
return s
