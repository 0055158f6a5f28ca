-- linear_extrude{fn =}: the number of slices of a twist follows the resolution.
return square{size = {6, 2}, center = true}:linear_extrude{height = 10, twist = 180, fn = 16}
