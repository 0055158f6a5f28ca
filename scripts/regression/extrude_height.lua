-- linear_extrude(h): the positional form.
local s = square{size = {6, 4}}:linear_extrude(5)
expect(s):volume(120, 1e-9):bounds({0, 0, 0}, {6, 4, 5})
return s
