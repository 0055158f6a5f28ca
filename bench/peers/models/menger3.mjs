// bench/models/menger3.lua for Manifold: a cube of side 27 minus the bars
// of levels 1 to 3, each bar 2 longer than the cube (from -1), in one
// n-ary difference. Every coordinate is an integer, so the geometry is the
// same to the bit.
import { Manifold, now, report } from '../common.mjs';

const side = 27, levels = 3;
const t0 = now();
const bars = [];
for (let level = 1; level <= levels; ++level) {
  const s = side / 3 ** level;
  const n = 3 ** (level - 1);
  for (let i = 0; i < n; ++i)
    for (let j = 0; j < n; ++j) {
      const a = (3 * i + 1) * s, b = (3 * j + 1) * s;
      bars.push(Manifold.cube([s, s, side + 2]).translate(a, b, -1));
      bars.push(Manifold.cube([s, side + 2, s]).translate(a, -1, b));
      bars.push(Manifold.cube([side + 2, s, s]).translate(-1, a, b));
    }
}
const result = Manifold.difference([Manifold.cube([side, side, side]), ...bars]);
result.getMesh();
report('menger3', now() - t0, result);
