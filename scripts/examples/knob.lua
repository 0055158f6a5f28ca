-- A knurled knob for a potentiometer or a 6 mm D-shaft: a tapering body whose
-- rim carries straight knurling ridges, a D-shaped shaft hole from below and a
-- pointer groove on the top.
--
--   versor scripts/examples/knob.lua -o knob.stl -D ridges=30
--
-- The knurled body is one linear extrusion of a ridged outline (the ridges
-- twist a little for grip); the hole and the groove are cut in one 3D
-- difference.

local diameter = param("diameter", 30, "outside diameter at the base, in mm")
local height = param("height", 16, "height in mm")
local ridges = param("ridges", 24, "number of knurling ridges")
local ridge_depth = param("ridge_depth", 1, "depth of the ridges in mm")
local twist = param("twist", 15, "twist of the ridges over the height, in degrees")
local taper = param("taper", 0.9, "top diameter as a fraction of the base's")
local shaft_d = param("shaft_d", 6.2, "shaft hole diameter in mm (6 mm shaft + play)")
local shaft_flat = param("shaft_flat", 4.7, "distance from the flat to the far side, in mm")
local shaft_depth = param("shaft_depth", 12, "depth of the shaft hole in mm")

-- The ridged outline: each ridge a rounded bump, 6 points a ridge.
local points_per_ridge = 6
local outline = {}
local r0 = diameter / 2
for i = 0, ridges * points_per_ridge - 1 do
  local a = 2 * math.pi * i / (ridges * points_per_ridge)
  local r = r0 - ridge_depth * (1 - math.cos(ridges * a)) / 2
  outline[#outline + 1] = {r * math.cos(a), r * math.sin(a)}
end
local body = polygon{points = outline}:linear_extrude{
  height = height, twist = twist, slices = 8, scale = taper}

-- The D hole: a circle with one side cut flat.
local d = circle{d = shaft_d, fn = 32} -
          square{size = {shaft_d, shaft_d}}:translate(-shaft_d / 2, shaft_flat - shaft_d / 2, 0)
local hole = d:linear_extrude{height = shaft_depth + 1}:translate(0, 0, -1)

-- The pointer: a groove across half the top, over the flat of the shaft.
local groove = cube{1.2, r0, 1.2}:translate(-0.6, 0, height - 0.8)
return difference{body, hole, groove}
