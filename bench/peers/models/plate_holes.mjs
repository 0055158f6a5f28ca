// bench/models/plate_holes.lua for Manifold: a 100×100×5 plate minus 100
// cylinders r = 3, h = 20, fn = 32 at (10i + 5, 10j + 5, -5), one n-ary
// difference.
import { Manifold, cylinder, now, report } from '../common.mjs';

const t0 = now();
const holes = [];
for (let i = 0; i < 10; ++i)
  for (let j = 0; j < 10; ++j) holes.push(cylinder(20, 3, 32).translate(10 * i + 5, 10 * j + 5, -5));
const result = Manifold.difference([Manifold.cube([100, 100, 5]), ...holes]);
result.getMesh();
report('plate_holes', now() - t0, result);
