// bench/models/rotated_cubes.lua for Manifold: 512 centered cubes of side
// 10, cube (i, j, k) turned 7i + 3j + k degrees about (1, 2, 3) and moved to
// (9i, 9j, 9k), one n-ary union.
import { Manifold, rotateTranslate, now, report } from '../common.mjs';

const t0 = now();
const parts = [];
for (let i = 0; i < 8; ++i)
  for (let j = 0; j < 8; ++j)
    for (let k = 0; k < 8; ++k) {
      const m = rotateTranslate(7 * i + 3 * j + k, [1, 2, 3], [9 * i, 9 * j, 9 * k]);
      parts.push(Manifold.cube([10, 10, 10], true).transform(m));
    }
const result = Manifold.union(parts);
result.getMesh();
report('rotated_cubes', now() - t0, result);
