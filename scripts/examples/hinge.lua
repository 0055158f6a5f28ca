-- One leaf of a two-leaf butt hinge, joined by a pin (a piece of 1.75 mm
-- filament, or a nail). Print leaf a and leaf b; their knuckles interleave.
--
--   versor scripts/examples/hinge.lua -o leaf_a.stl
--   versor scripts/examples/hinge.lua -o leaf_b.stl -D leaf=b
--
-- The leaf plate is a 2D outline (notches where the other leaf's knuckles
-- turn, countersunk-free screw holes) extruded; the knuckles are tubes along
-- the pin axis. One 3D union joins them.

local leaf = param("leaf", "a", "which leaf: a (knuckles 1, 3, 5) or b (knuckles 2, 4)")
local length = param("length", 50, "length along the pin in mm")
local width = param("width", 25, "width of the leaf from the pin axis in mm")
local t = param("t", 3, "leaf thickness in mm")
local knuckles = param("knuckles", 5, "number of knuckles of both leaves together (odd)")
local pin_d = param("pin_d", 2, "pin hole diameter in mm")
local clearance = param("clearance", 0.4, "gap between the leaves in mm")
local screw_d = param("screw_d", 3.5, "screw hole diameter in mm")
local fn = param("fn", 48, "segments of a full circle")

-- The pin axis is the x axis lifted to z = R; the knuckles are a little
-- thicker than the leaf, so the leaves fold flat with a small gap.
local R = 1.2 * t
local seg = length / knuckles
local first = leaf == "a" and 0 or 1

-- The plate in the x-y plane: from just past the pin hole to the width,
-- minus a notch (with clearance) where each knuckle of the other leaf turns.
-- Where a knuckle of this leaf ends the hinge, the plate stops short of it
-- by the clearance: the turned tube's end is off by rounding (cos 90° is not
-- 0 in floating point), and faces that almost meet would make slivers.
local y0 = pin_d / 2 + 0.8
local x_lo = first == 0 and clearance or 0
local x_hi = (knuckles - 1) % 2 == first and clearance or 0
local plate = square{size = {length - x_lo - x_hi, width - y0}}:translate(x_lo, y0, 0)
local notches, tubes = {}, {}
for k = 0, knuckles - 1 do
  local x0 = k * seg
  if k % 2 == first then
    -- This leaf's knuckle: a tube, shorter by the clearance at inner ends.
    local lo = k == 0 and 0 or clearance / 2
    local hi = k == knuckles - 1 and 0 or clearance / 2
    -- Turned by half a segment, so that no corner of the tube lies in the
    -- plane of the plate's top (they would meet in slivers).
    local ring = (circle{r = R, fn = fn} - circle{d = pin_d, fn = fn}):rotate(180 / fn)
    tubes[#tubes + 1] = ring:linear_extrude{height = seg - lo - hi}
      :rotate_about(90, {0, 1, 0}, {0, 0, 0}):translate(x0 + lo, 0, R)
  else
    -- (wider than the gap between this leaf's tubes: a notch side in the
    -- plane of a tube's end would make slivers)
    notches[#notches + 1] = square{size = {seg + 2 * clearance, R + clearance + 1}}
      :translate(x0 - clearance, y0 - 1, 0)
  end
end
-- Screw holes, two per leaf, in the middle of the plate's width.
local holes = {}
for _, fx in ipairs{0.2, 0.8} do
  holes[#holes + 1] = circle{d = screw_d, fn = 24, center = {length * fx, (width + R + y0) / 2}}
end
local outline = difference{plate, table.unpack(notches)} - union(holes)
return union{outline:linear_extrude{height = t}, table.unpack(tubes)}
