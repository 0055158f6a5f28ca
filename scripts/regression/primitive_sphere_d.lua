-- sphere{d =} is sphere{r = d / 2}.
local s = sphere{d = 12, fn = 20}
expect(s):manifold():genus(0)
return s:translate(1, 2, 3)
