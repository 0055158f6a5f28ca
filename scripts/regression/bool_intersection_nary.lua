-- intersection{...} of three cylinders along the axes (a Steinmetz solid).
local r, h = 5, 12
local z = cylinder{h = h, r = r, fn = 24, center = true}
local x = z:rotate(90, {0, 1, 0})
local y = z:rotate(90, {1, 0, 0})
local s = intersection{x, y, z}
-- Known problem (issue 4): when many scripts run at once in one process, this
-- result comes out with 216 or 236 triangles (the same volume to 1e-14 %);
-- run alone it is always 216. Until the cause is found the band is 10 %.
tolerance{triangles = 0.10}
expect(s):genus(0):bounds({-5, -5, -5}, {5, 5, 5}, 0.1)
return s
