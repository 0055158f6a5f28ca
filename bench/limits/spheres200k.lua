-- The issue's 200,000-sphere union.
local t = {}
for i = 1, 200000 do t[i] = sphere{r = 1, fn = 64}:translate(i * 3, 0, 0) end
return union(t)
