-- linear_extrude{slices =} without twist: layers that keep the volume.
local s = circle{r = 4, fn = 12}:linear_extrude{height = 6, slices = 5}
expect(s):volume(0.5 * 12 * 16 * math.sin(2 * math.pi / 12) * 6, 1e-9):genus(0)
return s
