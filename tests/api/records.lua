-- docs/API.md, "Transform records": every method and field, and the
-- world-frame functions giving the same records as the methods.
local function near(got, want, tol, what)
  assert(math.abs(got - want) <= (tol or 1e-12) * math.max(1, math.abs(want)),
         string.format("%s: got %.17g, expected %.17g", what, got, want))
end
local function vnear(got, want, tol, what)
  for i = 1, 3 do near(got[i], want[i], tol, what .. "[" .. i .. "]") end
end

local base = cube(10)
-- translate: numbers or a table
vnear(base:translate(1, 2, 3).transform.translate, {1, 2, 3}, 0, "translate(x, y, z)")
vnear(base:translate{1, 2, 3}.transform.translate, {1, 2, 3}, 0, "translate{x, y, z}")

-- the paper's merge: 90 about z, then 90 about x is 120 about (1,-1,1)/sqrt 3
local r = base:rotate(90, {0, 0, 1}):rotate(90, {1, 0, 0})
local t = r.transform
near(t.angle, 120, 1e-12, "merged angle")
local k = 1 / math.sqrt(3)
vnear(t.axis, {k, -k, k}, 1e-12, "merged axis")
local q = t.quaternion
near(q[1], 0.5, 1e-12, "quaternion w") near(q[2], 0.5, 1e-12, "quaternion x")
near(q[3], -0.5, 1e-12, "quaternion y") near(q[4], 0.5, 1e-12, "quaternion z")
-- t:matrix() moves (1,0,0) to (0,0,1)
vnear(t:matrix():apply{1, 0, 0}, {0, 0, 1}, 1e-12, "record matrix")
-- the old shape is unchanged
near(base.transform.angle, 0, 0, "immutable")

-- rotate{x, y, z}: OpenSCAD's order, about x, then y, then z
local e = base:rotate{x = 30, y = 20, z = 45}.transform.quaternion
local seq = base:rotate(30, {1, 0, 0}):rotate(20, {0, 1, 0}):rotate(45, {0, 0, 1}).transform.quaternion
for i = 1, 4 do near(e[i], seq[i], 1e-12, "Euler quaternion " .. i) end
local e2 = base:rotate{30, 20, 45}.transform.quaternion
for i = 1, 4 do near(e2[i], seq[i], 1e-12, "Euler array " .. i) end

-- rotate spins about the record center; rotate_about about any point
local spun = cube(2):with_center(1, 1, 1):rotate(90, {0, 0, 1})
vnear(spun:bounds().min, {0, 0, 0}, 1e-12, "spin about center keeps the box")
vnear(cube(2):with_center(1, 1, 1).transform.center, {1, 1, 1}, 0, "with_center")
local about = cube(1):rotate_about(180, {0, 0, 1}, {5, 0, 0})
vnear(about:bounds().min, {9, -1, 0}, 1e-12, "rotate_about pivot")
local about_q = cube(1):rotate_about(quat.axis_angle(180, {0, 0, 1}), {5, 0, 0})
vnear(about_q:bounds().min, {9, -1, 0}, 1e-12, "rotate_about with a quat")

-- scale: own frame, about the center
vnear(cube(1):scale(2, 3, 4).transform.scale, {2, 3, 4}, 0, "scale(x, y, z)")
vnear(cube(1):scale(2).transform.scale, {2, 2, 2}, 0, "scale(k)")
near(cube(1):scale{2, 3, 4}:volume(), 24, 1e-12, "scale{...} volume")

-- mirror, multmatrix: a new node, nothing lost
local m = cube(1):translate(2, 0, 0):mirror{1, 0, 0}
vnear(m:bounds().min, {-3, 0, 0}, 0, "mirror")
near(m:volume(), 1, 1e-12, "mirror keeps volume (and orientation)")
assert(m:is_manifold(), "mirrored mesh is outward")
local mm = cube(1):multmatrix{{2, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}
near(mm:volume(), 2, 1e-12, "multmatrix table") near(mm:bounds().max[1], 3, 0, "multmatrix t")
local shear = cube(1):multmatrix{{1, 1, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}
near(shear:volume(), 1, 1e-12, "shear keeps volume")
vnear(cube(1):multmatrix(matrix.translate(1, 2, 3)).transform.translate, {1, 2, 3}, 0,
      "multmatrix of a matrix value replays its steps")

-- colour and name ride along transforms
local red = cube(1):color("tomato"):name("lid")
local moved = red:translate(1, 0, 0):rotate(10, {0, 0, 1})
near(moved:color()[1], 1, 0, "tomato r") near(moved:color()[2], 99 / 255, 1e-15, "tomato g")
assert(moved:name() == "lid", "name kept")
near(cube(1):color{0.1, 0.2, 0.3, 0.4}:color()[4], 0.4, 0, "color table alpha")
near(cube(1):color("#ff000080"):color()[4], 128 / 255, 1e-15, "hex alpha")
near(cube(1):color("red", 0.25):color()[4], 0.25, 0, "name and alpha")
assert(cube(1):color() == nil and cube(1):name() == "", "no colour, no name")
assert(tostring(red):find('color #ff6347 name "lid"', 1, true), tostring(red))

-- world-frame functions: the same records as the methods
local s = cube(3)
assert(translate({1, 2, 3}, s).transform == s:translate(1, 2, 3).transform, "translate(v, s)")
assert(rotate(30, {0, 0, 1}, s).transform == s:rotate(30, {0, 0, 1}).transform, "rotate(a, axis, s)")
assert(rotate({30, 0, 45}, s).transform == s:rotate{x = 30, z = 45}.transform, "rotate({x,y,z}, s)")
assert(scale({2, 2, 2}, s).transform == s:scale(2).transform, "scale(v, s)")
vnear(mirror({0, 1, 0}, s):bounds().min, s:mirror{0, 1, 0}:bounds().min, 0, "mirror(v, s)")
near(multmatrix(matrix.scale(2), s):volume(), 216, 1e-12, "multmatrix(m, s)")
assert(color("red", s):color()[1] == 1, "color(c, s)")
assert(color("red", 0.5, s):color()[4] == 0.5, "color(c, a, s)")

-- records print as people read them
assert(tostring(r):find("cube 10×10×10 @ t=(0, 0, 0) rot 120° about", 1, true), tostring(r))
assert(tostring(t):find("120", 1, true), tostring(t))
-- the same shape compares equal; shapes can live in tables and be passed on
assert(r == r and r ~= base, "__eq")
local parts = {a = r, b = base}
local function lift(x) return x:translate(0, 0, 1) end
near(lift(parts.a).transform.translate[3], 1, 0, "passed to a function")
do
  local closed <close> = cube(1)
end
return r
