-- rotate_extrude{angle =}: a quarter of a ring, closed by its end caps.
local s = circle{r = 2, fn = 16, center = {8, 0}}:rotate_extrude{angle = 90, fn = 64}
expect(s):genus(0)
return s
