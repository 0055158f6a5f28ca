-- linear_extrude{scale = {sx, sy}}: different per axis.
return circle{r = 6, fn = 32}:linear_extrude{height = 8, scale = {1.5, 0.5}}
