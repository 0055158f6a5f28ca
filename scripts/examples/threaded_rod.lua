-- A threaded rod: a single-start thread made as a twisted extrusion. At every
-- height the cross-section is the same outline turned, and the outline's
-- radius rises and falls once around the circle with the thread's 60° profile,
-- so twisting it by one turn per pitch sweeps out a helix.
--
--   versor scripts/examples/threaded_rod.lua -o rod.stl -D length=40
--
-- Print with a nut designed 0.2-0.3 mm larger; fine threads below M6 need a
-- good printer.

local diameter = param("diameter", 8, "major (outside) diameter in mm")
local pitch = param("pitch", 1.25, "thread pitch in mm (M8 coarse: 1.25)")
local length = param("length", 16, "length of the rod in mm")
local segments = param("segments", 32, "points around the cross-section")
local slices_per_turn = param("slices_per_turn", 16, "extrusion layers per turn")
local right_hand = param("right_hand", true, "a right-hand thread (tighten clockwise)")

-- ISO metric: the thread depth of a 60° thread is 0.6134 · pitch (external).
local depth = 0.6134 * pitch
local r_major = diameter / 2
local r_minor = r_major - depth

-- The radius along one turn of the outline: a symmetric triangle with small
-- flats at crest and root (1/8 of the pitch each, as ISO), so the flanks are
-- straight lines at the thread angle.
local function profile(u)  -- u in [0, 1): a fraction of the turn = of the pitch
  local flat = 1 / 8
  local d = math.abs(u - 0.5) * 2  -- 0 at the crest, 1 at the root
  if d < flat then return r_major end
  if d > 1 - flat then return r_minor end
  return r_major - depth * (d - flat) / (1 - 2 * flat)
end

local outline = {}
for i = 0, segments - 1 do
  local a = 2 * math.pi * i / segments
  local r = profile(i / segments)
  outline[#outline + 1] = {r * math.cos(a), r * math.sin(a)}
end

local turns = length / pitch
-- Positive twist turns clockwise seen from +z (as OpenSCAD), which makes a
-- left-hand helix; a right-hand thread turns the other way.
local twist = 360 * turns * (right_hand and -1 or 1)
return polygon{points = outline}:linear_extrude{
  height = length, twist = twist, slices = math.ceil(turns * slices_per_turn)}
