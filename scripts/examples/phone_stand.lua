-- A desk stand for a phone or a small tablet: a side profile (a leaning back
-- rest, a base and a front lip that holds the phone) drawn as one polygon,
-- rounded with offsets, and extruded to the stand's width. A slot in the lip
-- lets a charging cable through. It prints lying on its side (the profile on
-- the bed), so every layer is a whole profile and the back rest cannot split
-- off along a layer line.
--
--   versor scripts/examples/phone_stand.lua -o stand.stl -D angle=60

local angle = param("angle", 65, "angle of the back rest from the desk, in degrees")
local depth = param("depth", 11, "thickness of the phone with its case, in mm")
local width = param("width", 70, "width of the stand in mm")
local back = param("back", 90, "length of the back rest in mm")
local base = param("base", 90, "depth of the base on the desk in mm")
local t = param("t", 5, "material thickness in mm")
local lip = param("lip", 12, "height of the front lip in mm")
local round = param("round", 1.5, "rounding of the edges in mm")
local cable = param("cable", 12, "width of the cable slot in the lip, in mm (0: none)")

local a = math.rad(angle)
local c, s = math.cos(a), math.sin(a)
-- The profile in the x-y plane (y up), the front at x = 0.
-- Base plate along the desk; the lip at the front; the back rest leaning
-- back from just behind the phone's slot, on a support strut.
local foot = depth + t               -- where the back rest meets the base
local top = {foot + back * c, back * s}
local profile = polygon{points = {
  {0, 0}, {base, 0}, {base, t},                       -- base, from the front
  {foot + back * c + t * s + t, t},                   -- under the back
  {top[1] + t * s, top[2] - t * c},                   -- up the back of the rest
  {top[1], top[2]},                                   -- the top
  {foot, t},                                          -- down the front of the rest
  {t, t}, {t, lip}, {0, lip},                          -- the phone's slot and the lip
}}
-- A window in the wedge under the back rest saves material: the wedge
-- shrunk by the material thickness.
local x_support = foot + back * c + t * s + t
local wedge = polygon{points = {{foot, t}, {x_support, t}, {top[1] + t * s, top[2] - t * c}, top}}
profile = profile - wedge:offset{delta = -t}
-- Round every corner: shrink, then grow back (convex corners), then the
-- other way (concave ones).
local rounded = profile:offset{r = -round, fn = 24}:offset{r = 2 * round, fn = 24}
                       :offset{r = -round, fn = 24}
local stand = rounded:linear_extrude{height = width}
if cable <= 0 then return stand end
-- The slot through the lip, in the middle of the width, down to 40 % of the
-- base's thickness so the cable can bend forward out of the phone.
local slot_floor = 0.4 * t
local slot = cube{t + 2, lip + 1 - slot_floor, cable}:translate(-1, slot_floor, (width - cable) / 2)
return stand - slot
