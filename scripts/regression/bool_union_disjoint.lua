-- union of operands whose boxes do not touch: joined without corefinement.
local u = union{cube(2), cube(2):translate(5, 0, 0), sphere{r = 1, fn = 12}:translate(10, 1, 1)}
expect(u):genus(0)
return u
