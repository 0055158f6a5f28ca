-- 2D difference: a washer.
local w = circle{r = 10, fn = 48} - circle{r = 4, fn = 48}
local s = w:linear_extrude{height = 2}
expect(s):genus(1)
return s
