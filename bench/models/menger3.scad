side = 27; levels = 3;
difference() {
  cube(side);
  for (level = [1:levels]) {
    s = side / pow(3, level); n = pow(3, level - 1);
    for (i = [0:n-1], j = [0:n-1]) {
      a = (3*i + 1) * s; b = (3*j + 1) * s;
      translate([a, b, -1]) cube([s, s, side + 2]);
      translate([a, -1, b]) cube([s, side + 2, s]);
      translate([-1, a, b]) cube([side + 2, s, s]);
    }
  }
}
