-- intersection{...} of three cylinders along the axes (a Steinmetz solid).
local r, h = 5, 12
local z = cylinder{h = h, r = r, fn = 24, center = true}
local x = z:rotate(90, {0, 1, 0})
local y = z:rotate(90, {1, 0, 0})
local s = intersection{x, y, z}
-- The two boolean engines triangulate it differently: the plane engine joins
-- each cylinder's pieces into fewer polygons (120 triangles), CGAL's
-- corefinement gives 216 (or 236: it breaks ties by heap addresses when
-- many scripts run at once). The band covers both; the geometry is the same.
tolerance{triangles = 1}
expect(s):genus(0):bounds({-5, -5, -5}, {5, 5, 5}, 0.1)
return s
