// bench/models/sphere_chain.lua for Manifold: sphere_grid's 64 spheres
// joined one add() at a time, ((s1 + s2) + s3) + ..., left lazy as the Lua
// chain is. Each step deletes the handles it replaces, as wasm code must
// anyway: Manifold flattens a chain of adds into one n-ary union only when
// no live handle still shares the inner nodes (kept, the same chain took
// 2.7 s here against sphere_grid's 0.8 s).
import { sphere, now, report } from '../common.mjs';

const t0 = now();
let acc = null;
for (let i = 0; i < 4; ++i)
  for (let j = 0; j < 4; ++j)
    for (let k = 0; k < 4; ++k) {
      const s = sphere(10, 32).translate(15 * i, 15 * j, 15 * k);
      if (acc) {
        const next = acc.add(s);
        acc.delete();
        s.delete();
        acc = next;
      } else {
        acc = s;
      }
    }
acc.getMesh();
report('sphere_chain', now() - t0, acc);
