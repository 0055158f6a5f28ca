-- A square plate with a circumscribed hole: volume = area × height.
local plate = polygon{
  points = {{0, 0}, {40, 0}, {40, 30}, {0, 30}},
}
local n = 24
local hole = {}
local rho = 5 / math.cos(math.pi / n)  -- fit = "outer": a 5 mm pin goes through
for i = 0, n - 1 do
  local a = 2 * math.pi * i / n
  hole[#hole + 1] = {20 + rho * math.cos(a), 15 + rho * math.sin(a)}
end
local pts = {{0, 0}, {40, 0}, {40, 30}, {0, 30}}
local path = {}
for i, p in ipairs(hole) do pts[#pts + 1] = p; path[#path + 1] = 4 + i end
local shape = polygon{points = pts, paths = {{1, 2, 3, 4}, path}}
local area = 1200 - 0.5 * n * rho * rho * math.sin(2 * math.pi / n)
assert(math.abs(shape:area() - area) < 1e-9, shape:area())
local solid = shape:linear_extrude{height = 3}
assert(math.abs(solid:volume() - 3 * area) < 1e-9)
assert(solid:genus() == 1)
assert(plate:area() == 1200)
return solid
