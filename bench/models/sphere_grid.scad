union() for (i = [0:3], j = [0:3], k = [0:3]) translate([15*i, 15*j, 15*k]) sphere(r = 10, $fn = 32);
