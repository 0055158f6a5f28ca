-- A bracket: a plate minus a row of holes, plus a rib, intersected with a
-- bounding box; volumes by inclusion–exclusion on the parts.
local n = 24
local function ngon(r) return 0.5 * n * r * r * math.sin(2 * math.pi / n) end
-- The boolean engine snaps its inputs to a grid of 2^-30 of the model's
-- extent (the cylinders' corners are on no grid), so volumes agree with the
-- closed forms to about 1e-9 of their size, not to the last bit.
local tol = 1e-8 * 4800
local plate = cube{60, 20, 4}
local holes = {}
for i = 0, 4 do
  holes[#holes + 1] = cylinder{h = 10, r = 2.5, fn = n}:translate(10 + 10 * i, 10, -3)
end
local drilled = difference{plate, table.unpack(holes)}
assert(math.abs(drilled:volume() - (60 * 20 * 4 - 5 * 4 * ngon(2.5))) < tol, drilled:volume())
assert(drilled:genus() == 5)
local rib = cube{60, 4, 16}:translate(0, 16, 0)
local bracket = drilled + rib
-- The rib overlaps the plate in a 60 × 4 × 4 block.
assert(math.abs(bracket:volume() - (drilled:volume() + 60 * 4 * 16 - 60 * 4 * 4)) < tol)
-- Keep x in [5, 55]: 5 mm of plate (no holes there) and rib come off each end.
local trimmed = bracket * cube{50, 30, 30}:translate(5, -5, -5)
local per_mm = 20 * 4 + 4 * 12  -- plate section plus the rib above it
assert(math.abs(trimmed:volume() - (bracket:volume() - 10 * per_mm)) < tol, trimmed:volume())
assert(trimmed:is_manifold())
local h = hull{cube(2), cube(2):translate(10, 0, 0), {0, 0, 8}}
assert(h:is_manifold() and h:volume() > 24)
return trimmed
