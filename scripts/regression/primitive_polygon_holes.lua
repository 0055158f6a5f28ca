-- polygon{points =, paths =}: extra paths are holes.
local p = polygon{
  points = {{0, 0}, {20, 0}, {20, 20}, {0, 20}, {5, 5}, {15, 5}, {15, 15}, {5, 15}},
  paths = {{1, 2, 3, 4}, {5, 6, 7, 8}},
}
expect(p):area(400 - 100, 1e-9)
local s = p:linear_extrude{height = 4}
expect(s):genus(1):volume(1200, 1e-9)
return s
