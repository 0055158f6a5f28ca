// What node needs with Manifold loaded and no geometry: bench/run subtracts
// this run's peak resident set from each model's to estimate the part of a
// model run's peak that its geometry takes.
import { memoryNow } from './common.mjs';

console.log(JSON.stringify({ model: 'baseline', ...memoryNow() }));
