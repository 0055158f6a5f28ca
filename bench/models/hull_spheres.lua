-- The hull of eight spheres at the corners of a box.
local parts = {}
for _, c in ipairs{{0, 0, 0}, {40, 0, 0}, {0, 30, 0}, {40, 30, 0}, {0, 0, 20}, {40, 0, 20}, {0, 30, 20}, {40, 30, 20}} do
  parts[#parts + 1] = sphere{r = 5, fn = 48}:translate(c)
end
return hull(parts)
