-- expect():triangles(lo, hi): a band.
local s = sphere{r = 4, fn = 16}
expect(s):triangles(100, 400)
return s
