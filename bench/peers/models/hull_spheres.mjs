// bench/models/hull_spheres.lua for Manifold: the hull of eight spheres
// r = 5, fn = 48 at the corners of a 40×30×20 box. The spheres' vertices
// (Versor's tessellation, common.mjs) go to Manifold.hull as points, in
// doubles, so the hull's vertices are Versor's exactly; its triangulation
// of coplanar facets may differ.
import { Manifold, sphereVertices, now, report } from '../common.mjs';

const corners = [[0, 0, 0], [40, 0, 0], [0, 30, 0], [40, 30, 0],
                 [0, 0, 20], [40, 0, 20], [0, 30, 20], [40, 30, 20]];
const t0 = now();
const points = corners.flatMap((c) => sphereVertices(5, 48, c));
const result = Manifold.hull(points);
result.getMesh();
report('hull_spheres', now() - t0, result);
