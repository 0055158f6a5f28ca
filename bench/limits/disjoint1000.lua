-- 1,000 disjoint spheres: the union is quick, the export's check is not.
local t = {}
for i = 1, 1000 do
  t[i] = sphere{r = 1, fn = 48}:translate((i % 10) * 3, (i // 10 % 10) * 3, (i // 100) * 3)
end
return union(t)
