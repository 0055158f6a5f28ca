-- A script may return several shapes: they are compared together.
return cube(2), sphere{r = 1, fn = 12}:translate(5, 1, 1)
