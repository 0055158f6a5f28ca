-- 64 overlapping spheres in a 4x4x4 grid: a union that takes seconds.
local t = {}
for x = 0, 3 do
  for y = 0, 3 do
    for z = 0, 3 do
      t[#t + 1] = sphere{r = 1, fn = 64}:translate(x * 1.5, y * 1.5, z * 1.5)
    end
  end
end
return union(t)
