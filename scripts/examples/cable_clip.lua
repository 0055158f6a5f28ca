-- A screw-on cable clip: a C-shaped ring that snaps over a cable, on a flat
-- tab with a screw hole. Drawn in 2D (circles, squares and 2D booleans) and
-- extruded once.
--
--   versor scripts/examples/cable_clip.lua -o clip.stl -D cable_d=8

local cable_d = param("cable_d", 6, "cable diameter in mm")
local wall = param("wall", 1.6, "ring thickness in mm")
local width = param("width", 8, "width of the clip (extrusion) in mm")
local opening = param("opening", 0.75, "snap opening as a fraction of the cable diameter")
local tab = param("tab", 12, "length of the screw tab in mm")
local screw_d = param("screw_d", 3.5, "screw hole diameter in mm")

local r_in = cable_d / 2
local r_out = r_in + wall
local ring = circle{r = r_out, fn = 64} - circle{r = r_in, fn = 64}
-- The opening at the top, narrower than the cable so it snaps in.
local gap = square{size = {cable_d * opening, r_out + 1}, center = false}:translate(-cable_d * opening / 2, 0, 0)
local clip = ring - gap

-- The tab: a plate under the ring, tangent to it, rounded at its end.
local base_y = -r_out
local plate = square{size = {2 * r_out + tab, wall}}:translate(-r_out, base_y, 0)
local tab_end = circle{r = wall / 2, fn = 16, center = {r_out + tab, base_y + wall / 2}}
-- A fillet where the ring meets the plate.
local fillet = square{size = {2 * r_out, r_out / 2}}:translate(-r_out, base_y, 0) -
               circle{r = r_in, fn = 64}
local body = union{clip, plate, tab_end, fillet}

-- The part lies on its side: x along the tab, y up, z across the width.
-- Stand it up so the screw goes along y: the hole is cut from a 3D body.
local solid = body:linear_extrude{height = width}
local hole = cylinder{h = wall + 2, d = screw_d, fn = 24}:rotate(-90, {1, 0, 0})
             :translate(r_out + tab / 2 + 0.5, base_y - 1, width / 2)
return solid - hole
