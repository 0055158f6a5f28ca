union() for (i = [0:7], j = [0:7], k = [0:7])
  translate([9*i, 9*j, 9*k]) rotate(a = 7*i + 3*j + k, v = [1, 2, 3]) cube(10, center = true);
