-- A twisted vase for "vase mode" (spiral outer wall) printing: the slicer
-- prints only the outside of this solid, in one continuous spiral. The
-- cross-section is a flower of rounded lobes; one twisted, tapering linear
-- extrusion makes the body.
--
--   versor scripts/examples/vase.lua -o vase.stl -D lobes=7 -D twist=120

local lobes = param("lobes", 6, "number of lobes around the vase")
local radius = param("radius", 30, "radius of the base, to the lobe tips, in mm")
local depth = param("depth", 4, "how far the lobes stand out, in mm")
local height = param("height", 100, "height in mm")
local twist = param("twist", 90, "twist from bottom to top, in degrees")
local top_scale = param("top_scale", 1.3, "how much wider the top is than the base")
local slices = param("slices", 30, "layers of the extrusion")
local points = param("points", 96, "points around the cross-section")

local outline = {}
for i = 0, points - 1 do
  local a = 2 * math.pi * i / points
  -- A smooth wave: lobes where cos(lobes * a) = 1.
  local r = radius - depth * (1 - math.cos(lobes * a)) / 2
  outline[#outline + 1] = {r * math.cos(a), r * math.sin(a)}
end

return polygon{points = outline}:linear_extrude{
  height = height, twist = twist, slices = slices, scale = top_scale}
