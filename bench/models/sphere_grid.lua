-- 64 overlapping spheres (fn = 32) on a 4×4×4 grid, spacing 1.5 r.
local parts = {}
for i = 0, 3 do
  for j = 0, 3 do
    for k = 0, 3 do
      parts[#parts + 1] = sphere{r = 10, fn = 32}:translate(15 * i, 15 * j, 15 * k)
    end
  end
end
return union(parts)
