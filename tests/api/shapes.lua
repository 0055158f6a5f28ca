-- docs/API.md, "Shapes": every constructor, its named and positional forms,
-- checked against closed forms.
local function near(got, want, tol, what)
  assert(math.abs(got - want) <= (tol or 1e-9) * math.max(1, math.abs(want)),
         string.format("%s: got %.17g, expected %.17g", what, got, want))
end
local function ngon(n, r) return 0.5 * n * r * r * math.sin(2 * math.pi / n) end

-- 2D
near(circle{r = 10, fn = 64}:area(), ngon(64, 10), 1e-12, "circle r=")
near(circle{d = 20, fn = 64}:area(), ngon(64, 10), 1e-12, "circle d=")
near(circle(10):area(), ngon(30, 10), 1e-12, "circle default fa=12 fs=2: 30 segments")
near(circle{r = 10, fa = 5, fs = 0.1}:area(), ngon(72, 10), 1e-12, "circle fa=")
-- tol: the fewest segments whose chord sagitta r (1 - cos(pi / n)) is at most tol
local n_tol = math.ceil(math.pi / math.acos(1 - 0.01 / 10))
near(circle{r = 10, tol = 0.01}:area(), ngon(n_tol, 10), 1e-12, "circle tol=")
assert(10 * (1 - math.cos(math.pi / n_tol)) <= 0.01, "sagitta within tol")
near(circle{r = 10, fn = 64, fit = "outer"}:area(), 64 * 100 * math.tan(math.pi / 64), 1e-12,
     "circle fit=outer")
local cb = circle{r = 1, fn = 4, center = {5, 6}}:bounds()
near(cb.min[1], 4, 1e-12, "circle center x") near(cb.max[2], 7, 1e-12, "circle center y")
near(square{size = {20, 10}}:area(), 200, 1e-12, "square size=")
near(square(3):area(), 9, 1e-12, "square(3)")
near(square{3, 4}:area(), 12, 1e-12, "square{3, 4}")
local sb = square{size = {20, 10}, center = true}:bounds()
near(sb.min[1], -10, 0, "square center") near(sb.max[2], 5, 0, "square center")
local ring = polygon{points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {2, 2}, {8, 2}, {8, 8}, {2, 8}},
                     paths = {{1, 2, 3, 4}, {5, 6, 7, 8}}}
near(ring:area(), 64, 1e-12, "polygon with a hole")
near(polygon{{0, 0}, {10, 0}, {0, 10}}:area(), 50, 1e-12, "polygon of points")

-- 3D
near(cube{size = {10, 20, 30}}:volume(), 6000, 1e-12, "cube size=")
near(cube{10, 20, 30}:volume(), 6000, 1e-12, "cube{x, y, z}")
local c = cube(10, true):bounds()
near(c.min[1], -5, 0, "cube center") near(c.max[3], 5, 0, "cube center")
near(cube{size = 2, center = true}:bounds().max[2], 1, 0, "cube{size =, center =}")
local s = sphere{r = 5, fn = 32}
assert(s:volume() < 4 / 3 * math.pi * 125 and s:volume() > 0.97 * 4 / 3 * math.pi * 125,
       "sphere volume " .. s:volume())
assert(s:is_manifold() and s:genus() == 0, "sphere closed, genus 0")
near(sphere(5):bounds().max[3], sphere{r = 5}:bounds().max[3], 0, "sphere(5) == sphere{r=5}")
near(sphere{d = 10, fn = 32}:volume(), s:volume(), 1e-12, "sphere d=")
near(cylinder{h = 10, r = 3, fn = 32}:volume(), 10 * ngon(32, 3), 1e-12, "cylinder")
near(cylinder(10, 3):volume(), cylinder{h = 10, r = 3}:volume(), 1e-12, "cylinder(h, r)")
near(cylinder{h = 9, r1 = 3, r2 = 0, fn = 32}:volume(), 3 * ngon(32, 3), 1e-12, "cone")
near(cylinder{h = 9, d1 = 6, d2 = 0, fn = 32}:volume(), 3 * ngon(32, 3), 1e-12, "cone d1=")
near(cylinder{h = 4, d = 6, fn = 32}:volume(), 4 * ngon(32, 3), 1e-12, "cylinder d=")
near(cylinder{h = 4, r = 1, center = true}:bounds().min[3], -2, 0, "cylinder center")
local frustum = cylinder{h = 3, r1 = 2, r2 = 1, fn = 40}
near(frustum:volume(), 3 / 3 * (ngon(40, 2) + ngon(40, 1) + math.sqrt(ngon(40, 2) * ngon(40, 1))),
     1e-12, "frustum")
local t = torus{R = 20, r = 5, fn = 64}
near(t:volume(), 2 * math.pi ^ 2 * 20 * 25, 0.01, "torus")
assert(t:genus() == 1, "torus genus 1")
near(torus(20, 5):volume(), torus{R = 20, r = 5}:volume(), 1e-12, "torus(R, r)")
local tet = polyhedron{points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                       faces = {{1, 3, 2}, {1, 2, 4}, {2, 3, 4}, {1, 4, 3}}}
near(tet:volume(), 1 / 6, 1e-15, "polyhedron")
for _, f in ipairs{"../data/good/cube_binary.stl", "../data/good/l_prism.off",
                   "../data/good/cube_quads.obj"} do
  local m = import(f)
  assert(m:is_manifold() and m:volume() > 0, "import " .. f)
end

-- 2D -> 3D
near(square(10):linear_extrude(5):volume(), 500, 1e-12, "linear_extrude(h)")
near(square(10):linear_extrude{height = 5, center = true}:bounds().min[3], -2.5, 0, "center")
near(square(10):linear_extrude{height = 6, scale = {2, 0.5}}:volume(), 650, 1e-9,
     "scale {x, y}: 6 * integral of 100 (1 + t) (1 - t / 2)")
local twisted = square{size = 10, center = true}:linear_extrude{height = 10, twist = 90, slices = 20}
assert(twisted:is_manifold(), "twisted extrusion is closed")
local top = twisted:bounds()
assert(top.max[1] > 5 and top.max[1] < 7.1, "twist turns the square: " .. top.max[1])
local annulus = square{2, 4}:translate(3, 0):rotate_extrude{fn = 64}
near(annulus:volume(), 4 * (ngon(64, 5) - ngon(64, 3)), 1e-9, "rotate_extrude")
near(square{2, 4}:translate(3, 0):rotate_extrude{angle = 90, fn = 64}:volume(),
     annulus:volume() / 4, 1e-9, "rotate_extrude angle=90")

-- defaults{} changes what follows
defaults{fn = 8}
near(circle(1):area(), ngon(8, 1), 1e-12, "defaults fn")
defaults{fn = 0, fa = 12, fs = 2}
near(circle(10):area(), ngon(30, 10), 1e-12, "defaults back")

return annulus
