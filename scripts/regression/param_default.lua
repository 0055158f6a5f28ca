-- param(name, default, help): the suite runs with the defaults.
local n = param("n", 5, "number of steps")
local h = param("h", 1.5, "step height")
local steps = {}
for i = 0, n - 1 do steps[#steps + 1] = cube{10, 3 * (n - i), h}:translate(0, 0, i * h) end
local s = union(steps)
expect(s):volume(10 * 3 * h * n * (n + 1) / 2, 1e-9)
return s
