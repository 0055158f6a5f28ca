// bench/models/diff_chain.lua for Manifold: a 60×60×20 box minus 200 tilted
// cylinders (r = 2, h = 80, fn = 24, centered) one at a time, each step
// evaluated (volume()) before the next. Prints, besides the usual fields,
// the mean ms per step over the first 10 and the last 10 steps (and every
// step's ms on stderr when PEER_STEPS is set).
import { Manifold, cylinder, rotateTranslate, now, report } from '../common.mjs';

const steps = [];
const t0 = now();
let s = Manifold.cube([60, 60, 20]);
for (let n = 0; n < 200; ++n) {
  const t = now();
  const i = n % 20, j = Math.floor(n / 20);
  const angle = 8 + ((37 * n) % 17);
  const axis = [1 + (n % 5), ((3 * n) % 7) - 3, (n % 3) - 1];
  const c = cylinder(80, 2, 24, true).transform(
    rotateTranslate(angle, axis, [1.5 + 3 * i, 3 + 6 * j, 10]));
  const next = s.subtract(c);
  next.volume(); // forces this step's evaluation
  s.delete();
  c.delete();
  s = next;
  steps.push(now() - t);
}
s.getMesh();
const ms = now() - t0;
const mean = (a) => Number((a.reduce((x, y) => x + y, 0) / a.length).toFixed(2));
report('diff_chain', ms, s, { first10_ms: mean(steps.slice(0, 10)), last10_ms: mean(steps.slice(-10)) });
if (process.env.PEER_STEPS) console.error(steps.map((x) => x.toFixed(1)).join(' '));
