-- tol =: segments from the maximum chord error.
return sphere{r = 10, tol = 0.05}
