-- s:decimate{faces =}: fewer triangles, still closed.
local s = sphere{r = 8, fn = 32}:decimate{faces = 200}
expect(s):triangles(150, 200):manifold():genus(0)
return s
