-- offset{delta =}: mitered corners stay sharp.
local o = offset{square{size = {10, 10}}, delta = 1}
expect(o):area(144, 1e-9)
return o:linear_extrude{height = 1}
