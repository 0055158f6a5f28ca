-- 2D n-ary forms: union{}, difference{}, intersection{}.
local dots = {}
for i = 0, 4 do dots[#dots + 1] = circle{r = 1, fn = 12, center = {4 + 4 * i, 5}} end
local plate = difference{square{size = {24, 10}}, union(dots)}
local clipped = intersection{plate, square{size = {20, 20}}:translate(2, -5, 0)}
local s = clipped:linear_extrude{height = 1.5}
expect(s):genus(5)
return s
