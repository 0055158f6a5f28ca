-- polygon{points =}: a concave L.
local l = polygon{points = {{0, 0}, {10, 0}, {10, 2}, {2, 2}, {2, 8}, {0, 8}}}
expect(l):area(20 + 12, 1e-9)
return l:linear_extrude{height = 3}
