-- A J-shaped wall hook (coats, bags, headphones): a back plate screwed to
-- the wall, a round hook at its foot and a rounded tip that keeps things on.
-- The profile is drawn in 2D and extruded, so the part prints lying on its
-- side with the layers along the hook's curve (the strong way); the
-- countersunk screw holes are cut from the solid.
--
--   versor scripts/examples/wall_hook.lua -o hook.stl -D hook_r=20

local length = param("length", 70, "length of the back plate in mm")
local width = param("width", 16, "width of the hook (extrusion) in mm")
local t = param("t", 5, "material thickness in mm")
local hook_r = param("hook_r", 14, "inside radius of the hook in mm")
local tip = param("tip", 10, "height of the tip above the hook's center in mm")
local screw_d = param("screw_d", 4, "screw shank diameter in mm")
local head_d = param("head_d", 8, "countersunk head diameter in mm")
local fn = param("fn", 64, "segments of a full circle")

-- Profile in the x-y plane: the wall is the line x = 0, up is +y.
local cy = t + hook_r                              -- height of the hook's center
local cx = t + hook_r
local ring = circle{r = hook_r + t, fn = fn, center = {cx, cy}} -
             circle{r = hook_r, fn = fn, center = {cx, cy}}
local lower_half = ring * square{size = {2 * (hook_r + t) + 2, hook_r + t + 1}}:translate(-1, -1, 0)
local back = square{size = {t, length - cy}}:translate(0, cy - 0.5, 0)
local back_end = circle{d = t, fn = fn / 2, center = {t / 2, length - 0.5}}
local tip_x = cx + hook_r
local tip_bar = square{size = {t, tip}}:translate(tip_x, cy - 0.5, 0)
local tip_end = circle{d = t, fn = fn / 2, center = {tip_x + t / 2, cy + tip - 0.5}}
local profile = union{lower_half, back, back_end, tip_bar, tip_end}

local hook = profile:linear_extrude{height = width}

-- Two countersunk holes through the back plate, along x, the head on the
-- room side (x = t).
local function screw_hole(y)
  local shank = cylinder{h = t + 2, d = screw_d, fn = 24}
  local sink = cylinder{h = (head_d - screw_d) / 2 + 0.01, r1 = screw_d / 2, r2 = head_d / 2, fn = 24}
               :translate(0, 0, t + 1 - (head_d - screw_d) / 2)
  return (shank + sink):rotate_about(90, {0, 1, 0}, {0, 0, 0}):translate(-1, y, width / 2)
end
local top_hole = length - t - head_d / 2
local low_hole = math.max(cy + hook_r / 2, top_hole - 30)
-- (For the regression suite: the two boolean engines cut the countersinks'
-- cones into 796 and 700 triangles, the same solid.)
tolerance{triangles = 0.15}
return difference{hook, screw_hole(top_hole), screw_hole(low_hole)}
