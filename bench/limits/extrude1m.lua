-- linear_extrude of one polygon of 1,000,000 points: a 500,000-gon with 100
-- holes of 5,000 points each. polygon{} checks it with one CGAL
-- triangulation (minutes: each hole point conflicts with the whole ring),
-- linear_extrude triangulates it again.
local points, paths = {}, {}
local function ring(cx, cy, r, n, sense)
  local path = {}
  for i = 0, n - 1 do
    local a = sense * 2 * math.pi * i / n
    points[#points + 1] = {cx + r * math.cos(a), cy + r * math.sin(a)}
    path[#path + 1] = #points
  end
  paths[#paths + 1] = path
end
ring(0, 0, 100, 500000, 1)
for i = 0, 9 do
  for j = 0, 9 do ring(-63 + 14 * i, -63 + 14 * j, 5, 5000, -1) end
end
return polygon{points = points, paths = paths}:linear_extrude{height = 10}
