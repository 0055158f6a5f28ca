difference() {
  cube([100, 100, 5]);
  for (i = [0:9], j = [0:9]) translate([10*i + 5, 10*j + 5, -5]) cylinder(r = 3, h = 20, $fn = 32);
}
