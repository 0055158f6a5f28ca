-- tolerance{}: this script's comparison allows more (a coarse sphere that
-- a kernel change may tessellate differently).
tolerance{volume = 1e-3, area = 1e-3, triangles = 0.5, hausdorff = 0.05, bounds = 0.05}
return sphere{r = 6, fn = 18}
