-- square{size =} and square{..., center = true}, extruded.
local a = square{size = {20, 10}}
local b = square{size = {4, 4}, center = true}:translate(30, 0, 0)
expect(a):area(200, 1e-9)
return (a + b):linear_extrude{height = 1}
