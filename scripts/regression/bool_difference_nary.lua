-- difference{a, b, c, ...}: a minus the union of the rest.
local plate = cube{30, 10, 3}
local holes = {}
for i = 0, 2 do holes[#holes + 1] = cylinder{h = 5, r = 2, fn = 16}:translate(5 + 10 * i, 5, -1) end
local d = difference{plate, table.unpack(holes)}
expect(d):genus(3)
return d
