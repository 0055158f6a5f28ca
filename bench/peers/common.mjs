// Shared by the peer models: Manifold's wasm module, Versor's tessellation
// and rotation conventions rebuilt with Manifold's API, and the one JSON line
// each model prints for bench/run.
//
// Loading the wasm module happens here, at import, before a model starts its
// clock: the in-process time ("ms") covers building the operands through
// getMesh() of the result, never module load.
import Module from 'manifold-3d';

// Manifold's C++ heap is the wasm instance's linear memory. Emscripten's sbrk
// never gives pages back and the memory never shrinks, so its size after a
// model is the heap's high-water mark, rounded up by emscripten's growth step
// (a growth asks for at least 1.2× the old size: the size is at most 20 %
// above the true peak once the heap has grown). The module does not export
// its memory, so the one instantiate call is watched for the instance's
// exported WebAssembly.Memory.
let memory = null;
const instantiate = WebAssembly.instantiate;
WebAssembly.instantiate = async (...args) => {
  const result = await instantiate(...args);
  const instance = result instanceof WebAssembly.Instance ? result : result.instance;
  for (const e of Object.values(instance.exports))
    if (e instanceof WebAssembly.Memory) memory = e;
  return result;
};
export const wasm = await Module();
WebAssembly.instantiate = instantiate;
wasm.setup();
export const { Manifold } = wasm;

const MB = 1024 * 1024;
const mb = (bytes) => Number((bytes / MB).toFixed(1));

// The end of the last nonzero word of the wasm memory. Wasm memory starts
// zeroed and sbrk hands it out bottom up (static data and stack below the
// heap), and freeing writes nothing past the highest block ever handed out,
// so this is the heap's high-water mark as touched memory, the measure that
// matches a resident set (it misses only a zero tail of the top block).
function touchedTop() {
  const words = new Uint32Array(memory.buffer);
  let i = words.length;
  while (i > 0 && words[i - 1] === 0) --i;
  return 4 * i;
}

// Node's peak resident set so far (getrusage ru_maxrss, KB; bench/run
// subtracts the peak of a run that only loads the module,
// bench/peers/baseline.mjs, from a model's), then the wasm memory's size and
// its touched top (MB). The peak is read first: the scan reads the untouched
// pages above the top, and those reads count in node's resident set (16 MB
// more for the baseline). At load the top is 0.1 MB (static data and stack).
export function memoryNow() {
  const maxrss_kb = process.resourceUsage().maxRSS;
  return {
    maxrss_kb,
    heap_MB: memory ? mb(memory.buffer.byteLength) : null,
    heap_top_MB: memory ? mb(touchedTop()) : null,
  };
}

// sin and cos of degrees, exact at multiples of 90° and equal halves at odd
// multiples of 45°, as Versor's own (kernel/math/quaternion.cpp).
export function sincosDegrees(deg) {
  const r = ((deg % 360) + 360) % 360;
  const h = Math.SQRT1_2;
  const exact = { 0: [0, 1], 45: [h, h], 90: [1, 0], 135: [h, -h], 180: [0, -1],
                  225: [-h, -h], 270: [-1, 0], 315: [-h, h] };
  if (r in exact) return exact[r];
  const rad = (r * Math.PI) / 180;
  return [Math.sin(rad), Math.cos(rad)];
}

// Rotation by `deg` about `axis` (right-handed, through the origin), then a
// translation by t, as a column-major 4×4 for Manifold.transform. Rodrigues:
// R = cos θ I + sin θ [k]× + (1 − cos θ) k kᵀ. Versor composes the same map
// from a quaternion; the two agree to rounding.
export function rotateTranslate(deg, axis, t = [0, 0, 0]) {
  const len = Math.hypot(axis[0], axis[1], axis[2]);
  const [x, y, z] = axis.map((a) => a / len);
  const [s, c] = sincosDegrees(deg);
  const v = 1 - c;
  // rows of R
  const r = [
    [c + x * x * v, x * y * v - z * s, x * z * v + y * s],
    [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
    [z * x * v - y * s, z * y * v + x * s, c + z * z * v],
  ];
  return [
    r[0][0], r[1][0], r[2][0], 0,
    r[0][1], r[1][1], r[2][1], 0,
    r[0][2], r[1][2], r[2][2], 0,
    t[0], t[1], t[2], 1,
  ];
}

// Versor's (and OpenSCAD's) sphere, kernel/geometry/primitives.cpp: `n`
// points around each of (n + 1) / 2 rings, ring k at polar angle
// 180°·(k + ½)/rings, the first point of each ring on +x. Manifold.sphere
// would be a refined octahedron with other vertices and counts, so the
// points are computed here, in doubles, with Versor's own arithmetic.
export function sphereVertices(r, n, center = [0, 0, 0]) {
  const rings = Math.floor((n + 1) / 2);
  const out = [];
  for (let k = 0; k < rings; ++k) {
    const phi = (Math.PI * (k + 0.5)) / rings;
    const rho = r * Math.sin(phi), z = r * Math.cos(phi);
    for (let j = 0; j < n; ++j) {
      const a = (2 * Math.PI * j) / n;
      out.push([center[0] + rho * Math.cos(a), center[1] + rho * Math.sin(a), center[2] + z]);
    }
  }
  return out;
}

// The sphere as a solid: the hull of those points. Every point is a hull
// vertex, so it has Versor's vertices to the bit and Versor's 2·n·rings − 4
// triangles; only the diagonals of each band quad may differ. (Manifold's
// Mesh constructor would keep Versor's diagonals too, but Mesh holds
// float32 positions: rounded, the quads are no longer planar within
// Manifold's tolerance, and sphere_grid came out with 46,272 triangles and
// 0.003 less volume instead of 33,216 and Versor's volume to 12 digits.
// Manifold merges the planar quads it is given and retriangulates them;
// with float32 input it sees slivers of non-planar triangles.)
export function sphere(r, n) {
  return Manifold.hull(sphereVertices(r, n));
}

// Versor's cylinder (fn segments, first point on +x, fan caps) is
// Manifold.cylinder with the same segments: same vertices (Manifold's are
// exact at quarter turns, Versor's std::cos(π/2) is 6e-17), same 4n − 4
// triangles; only the caps' diagonals may differ.
export function cylinder(h, r, n, center = false) {
  return Manifold.cylinder(h, r, r, n, center);
}

export const now = () => performance.now();

// The one line bench/run reads, after the clock has stopped. `extra` adds
// model-specific fields. Manifold's genus() is 1 − χ/2 of the whole mesh;
// Versor's genus sums it over connected surfaces, so where a result has
// `shells` > 1 (cavities, separate parts) Versor's figure is
// genus + shells − 1 (rotated_cubes: 20 + 43 − 1 = 62, both engines).
// The memory fields are taken first, before decompose() copies the result.
export function report(model, ms, result, extra = {}) {
  const mem = memoryNow();
  const parts = result.decompose();
  const shells = parts.length;
  for (const p of parts) p.delete();
  const line = {
    model,
    ms: Number(ms.toFixed(1)),
    triangles: result.numTri(),
    volume: Number(result.volume().toPrecision(12)),
    genus: result.genus(),
    shells,
    ...mem,
    ...extra,
  };
  console.log(JSON.stringify(line));
}
