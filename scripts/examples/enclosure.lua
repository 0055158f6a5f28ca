-- A parametric electronics enclosure: an open box with rounded corners and
-- four screw bosses inside, and a lid that sits on it with countersunk-free
-- screw holes over the bosses. Print each part on its own:
--
--   versor scripts/examples/enclosure.lua -o box.stl
--   versor scripts/examples/enclosure.lua -o lid.stl -D part=lid
--
-- Everything is a 2D outline extruded; each part needs a single 3D boolean.

local part = param("part", "box", "which part to make: box or lid")
local inner_x = param("inner_x", 60, "inside length in mm")
local inner_y = param("inner_y", 40, "inside width in mm")
local inner_h = param("inner_h", 20, "inside height in mm")
local wall = param("wall", 2, "wall thickness in mm")
local corner = param("corner", 4, "outside corner radius in mm")
local boss_d = param("boss_d", 7, "screw boss diameter in mm")
local screw_d = param("screw_d", 2.5, "pilot hole for the screw in mm (M3 self-tapping)")
local lid_h = param("lid_h", 2, "lid thickness in mm")

-- A rectangle with rounded corners, centered on the origin.
local function rounded_rect(x, y, r)
  return square{size = {x - 2 * r, y - 2 * r}, center = true}:offset{r = r, fn = 32}
end

local outer = rounded_rect(inner_x + 2 * wall, inner_y + 2 * wall, corner)
local inner = rounded_rect(inner_x, inner_y, math.max(corner - wall, 0.5))

-- Boss centers: in the inside corners, each boss sunk into both walls by a
-- fifth of its radius (a boss that only touched a wall would meet it in a
-- single edge, which no slicer can print).
local inset = boss_d / 2 * 0.8
local bosses = {}
for _, sx in ipairs{-1, 1} do
  for _, sy in ipairs{-1, 1} do
    bosses[#bosses + 1] = {sx * (inner_x / 2 - inset), sy * (inner_y / 2 - inset)}
  end
end
local function at_bosses(d)
  local holes = {}
  for _, c in ipairs(bosses) do holes[#holes + 1] = circle{d = d, fn = 24, center = c} end
  return union(holes)
end

if part == "lid" then
  -- The lid: the outline, a lip that fits inside the walls, screw holes.
  local plate = (outer - at_bosses(screw_d + 0.4)):linear_extrude{height = lid_h}
  local lip_ring = inner - offset{inner, delta = -1.2}
  local lip = (lip_ring - at_bosses(boss_d + 0.6)):linear_extrude{height = 2}:translate(0, 0, lid_h - 0.01)
  return plate + lip
end

-- The box: the outline extruded to full height, minus the cavity above the
-- floor. The cavity is a 2D region: the inside without the bosses, plus the
-- screws' pilot holes in them. One 3D difference makes the whole box.
local total_h = wall + inner_h
local cavity = (inner - at_bosses(boss_d)) + at_bosses(screw_d)
return outer:linear_extrude{height = total_h} -
       cavity:linear_extrude{height = inner_h + 1}:translate(0, 0, wall)
