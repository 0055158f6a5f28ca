// bench/models/sphere_grid.lua for Manifold: 64 spheres r = 10, fn = 32
// (Versor's tessellation, common.mjs) on a 4×4×4 grid, spacing 15, one
// n-ary union.
import { Manifold, sphere, now, report } from '../common.mjs';

const t0 = now();
const parts = [];
for (let i = 0; i < 4; ++i)
  for (let j = 0; j < 4; ++j)
    for (let k = 0; k < 4; ++k) parts.push(sphere(10, 32).translate(15 * i, 15 * j, 15 * k));
const result = Manifold.union(parts);
result.getMesh();
report('sphere_grid', now() - t0, result);
