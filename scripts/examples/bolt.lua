-- An ISO metric M8×1.25 bolt with a real thread, and the nut that fits it.
--
-- The thread is the ISO basic 60° profile (flats of P/8 at the crest and P/4
-- at the root) swept along a helix with Frenet frames, which keep the profile
-- facing the axis (rotation-minimising frames would turn it away by the
-- helix's torsion, about 20° a turn here). The profile lies in the plane
-- normal to the helix; at this helix angle (3.4°) its section through the
-- axis is 0.2 % wider than ISO's. The tip has a 45° run-out chamfer down to
-- the root; the head is a hexagon 13 across the flats. The nut is a hexagon
-- minus the same sweep and bore grown by the clearance, so the two never
-- meet: the script checks that their intersection is empty.
--
--   versor scripts/examples/bolt.lua -o bolt.stl
--   versor scripts/examples/bolt.lua -D part=both -o bolt_and_nut.stl
--   versor scripts/examples/bolt.lua -D part=parts -o bolt.3mf
--   versor scripts/examples/bolt.lua -D part=nut -D clearance=0.2 -o nut.stl

local d = param("diameter", 8, "major diameter in mm")
local P = param("pitch", 1.25, "pitch in mm (M8 coarse: 1.25)")
local length = param("length", 16, "shank length under the head in mm")
local thread = param("thread", 12, "threaded length from the tip in mm")
local clearance = param("clearance", 0.15, "nut clearance on every flank, in mm")
local fn = param("fn", 40, "segments per turn")
local part = param("part", "bolt", "what to return: bolt, nut, both (one mesh) or parts (two shapes)")

local H = math.sqrt(3) / 2 * P           -- height of the sharp 60° triangle
local r_major = d / 2
local r_minor = r_major - 5 / 8 * H       -- ISO basic minor radius of the thread
local tan30 = math.tan(math.rad(30))
local sink = 0.1                          -- the profile reaches this far into the core

-- The profile in the sweep's frame: u points at the axis (Frenet's normal),
-- v along the binormal (nearly the axis). Half-widths from the flats: P/16 at
-- the crest, 3P/8 (+ the sink's share of the flanks) at the root. The nut's
-- groove is the profile grown by the clearance, cut where the nut's bore
-- takes over (grown whole, neighbouring turns would overlap).
local function profile(grow)
  local crest, root = P / 16, P / 2 - P / 8
  local p = polygon{
    {sink, -(root + sink * tan30)}, {sink, root + sink * tan30},
    {r_minor - r_major, crest}, {r_minor - r_major, -crest},
  }
  if grow == 0 then return p end
  local keep = square{size = {2 * P, 2 * P}}:translate(-2 * P - grow + 0.05, -P)
  return p:offset{delta = grow} * keep
end

-- The helix starts a turn below the tip so the chamfer cuts a whole thread.
local turns = thread / P + 1
local path = helix{r = r_minor, pitch = P, turns = turns, fn = fn}
for _, p in ipairs(path) do p[3] = p[3] - P end
local function thread_sweep(grow)
  return sweep{profile = profile(grow), path = path, frames = "frenet"}
end

local core = cylinder{h = length, r = r_minor, fn = fn}
local shank = cylinder{h = length - thread, r = r_major, fn = fn}:translate(0, 0, thread)
local tip = cylinder{h = length, r1 = r_minor - 0.2, r2 = r_minor - 0.2 + length, fn = fn}
local hex_r = 13 / 2 / math.cos(math.rad(30))
local head = cylinder{h = 5.3, r = hex_r, fn = 6}:translate(0, 0, length)
local bolt = ((core + thread_sweep(0) + shank) * tip + head):name("bolt"):color("silver")

-- The nut, 6.5 high, turned onto the thread 2 mm above the tip.
local nut_bore = cylinder{h = length, r = r_minor + clearance, fn = fn} + thread_sweep(clearance)
local nut = (cylinder{h = 6.5, r = hex_r, fn = 6}:translate(0, 0, 2) - nut_bore):name("nut"):color("goldenrod")

expect(bolt):manifold():genus(0)
expect(nut):manifold():genus(1)
expect(bolt * nut):volume(0, 1e-9)
if part == "nut" then return nut end
if part == "both" then return (bolt + nut):name("bolt and nut") end
if part == "parts" then return {bolt = bolt, nut = nut} end  -- -o bolt.3mf: two named objects
return bolt
