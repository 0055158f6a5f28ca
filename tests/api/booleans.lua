-- docs/API.md, "Booleans and operations" and "Queries".
local function near(got, want, tol, what)
  assert(math.abs(got - want) <= (tol or 1e-9) * math.max(1, math.abs(want)),
         string.format("%s: got %.17g, expected %.17g", what, got, want))
end
local a, b = cube(2), cube(2):translate(1, 1, 1)
near((a + b):volume(), 15, 1e-12, "a + b")
near((a - b):volume(), 7, 1e-12, "a - b")
near((a * b):volume(), 1, 1e-12, "a * b")
local c = cube(2):translate(1, 0, 0)
near(union{a, b, c}:volume(), union(a, b, c):volume(), 1e-12, "union{...} == union(...)")
near(union{a, c}:volume(), 12, 1e-12, "union of two")
near(difference{a, b, c}:volume(), 4, 1e-12, "difference: first minus the rest")
near(intersection{a, b}:volume(), 1, 1e-12, "intersection")
near(union{cube(1), cube(1):translate(5, 0, 0)}:volume(), 2, 1e-12, "disjoint union")

-- hull of shapes and points
near(hull{cube(1), cube(1):translate(2, 0, 0)}:volume(), 3, 1e-12, "hull of shapes")
near(hull{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}:volume(), 1 / 6, 1e-12, "hull of points")
near(hull{cube(1), {0, 0, 3}}:volume(), 1 + 2 / 3, 1e-12, "hull of a shape and a point")

-- minkowski of convex shapes: a cube grown by a cube
near(minkowski{cube(2), cube(1, true)}:volume(), 27, 1e-12, "minkowski")

-- 2D booleans and offsets
local sq = square(10)
near((sq - square(4):translate(3, 3)):area(), 84, 1e-12, "2D difference")
near((sq + square(10):translate(5, 0)):area(), 150, 1e-12, "2D union")
near((sq * square(10):translate(5, 5)):area(), 25, 1e-12, "2D intersection")
near(offset{sq, delta = 1}:area(), 144, 1e-9, "offset delta (miter)")
-- chamfer: each corner cut at distance 1 from the old vertex (Clipper square join)
near(offset{sq, delta = 1, chamfer = true}:area(), 144 - 4 * (math.sqrt(2) - 1) ^ 2, 1e-7,
     "offset chamfer")
local grown = offset{sq, r = 1, fn = 64}:area()
assert(grown > 140 + 0.98 * math.pi and grown < 140 + math.pi, "offset r rounds: " .. grown)
near(sq:offset{delta = -1}:area(), 64, 1e-9, "s:offset shrinks")

-- mesh operations
local ball = sphere{r = 5, fn = 16}
local finer = ball:subdivide{method = "loop", iterations = 1}
assert(finer:triangles() == 4 * ball:triangles() and finer:is_manifold(), "loop: 4x faces")
assert(ball:subdivide{method = "sqrt3", iterations = 1}:triangles() == 3 * ball:triangles(),
       "sqrt3: 3x faces")
local coarse = sphere{r = 5, fn = 64}:decimate{faces = 500}
assert(coarse:triangles() <= 500 and coarse:is_manifold(), "decimate: " .. coarse:triangles())
local smooth = cube(10):subdivide{method = "loop", iterations = 2}:smooth{iterations = 3}
assert(smooth:is_manifold() and smooth:volume() > 0, "smooth")
local fixed, report = ball:repair()
assert(fixed:volume() == ball:volume() and not report.changed, "repair of a good mesh changes nothing")

-- queries
local box = cube{2, 3, 4}
near(box:volume(), 24, 0, "volume") near(box:area(), 52, 0, "area")
local bb = box:bounds()
assert(bb.min[1] == 0 and bb.max[3] == 4, "bounds")
assert(box:triangles() == 12, "triangles")
assert(box:genus() == 0 and box:is_manifold(), "genus, manifold")
assert((cube(3, true) - cylinder{h = 5, r = 1, center = true}):genus() == 1, "a hole: genus 1")
near(square(3):area(), 9, 0, "2D area")
return a - b
