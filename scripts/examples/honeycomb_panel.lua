-- A honeycomb panel: a plate with a solid frame and a field of hexagonal
-- holes, light and stiff (speaker grilles, fan guards, drawer bottoms). The
-- holes are cut in 2D (Clipper, fast even with hundreds of holes) and the
-- result is extruded once.
--
--   versor scripts/examples/honeycomb_panel.lua -o panel.stl -D cell=8

local width = param("width", 80, "panel width in mm")
local height = param("height", 60, "panel height in mm")
local thickness = param("thickness", 3, "panel thickness in mm")
local cell = param("cell", 10, "hexagon size across the flats, in mm")
local rib = param("rib", 1.6, "rib between two cells, in mm")
local frame = param("frame", 5, "solid frame around the cells, in mm")
local corner = param("corner", 3, "corner radius in mm")

local plate = square{size = {width - 2 * corner, height - 2 * corner}, center = true}
              :offset{r = corner, fn = 32}

-- Hexagons with flats at top and bottom: circumradius = across-flats / √3.
local hole_flats = cell - rib
local hex = circle{r = hole_flats / math.sqrt(3), fn = 6}
local dx = cell * math.sqrt(3) / 2   -- column spacing of the honeycomb
local dy = cell                      -- row spacing; odd columns shift by half

-- Only whole cells inside the frame.
local keep_x, keep_y = width / 2 - frame, height / 2 - frame
local half_w, half_h = hole_flats / math.sqrt(3), hole_flats / 2
local holes = {}
local columns = math.floor(keep_x / dx)
for i = -columns, columns do
  local shift = (i % 2 == 0) and 0 or dy / 2
  for j = -math.ceil(keep_y / dy) - 1, math.ceil(keep_y / dy) + 1 do
    local x, y = i * dx, j * dy + shift
    if math.abs(x) + half_w <= keep_x and math.abs(y) + half_h <= keep_y then
      holes[#holes + 1] = hex:translate(x, y, 0)
    end
  end
end

return difference{plate, table.unpack(holes)}:linear_extrude{height = thickness}
