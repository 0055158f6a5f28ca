-- The three styles give the same record for the same steps: matrix stack,
-- object records, and the explicit matrix they build.
push()
  translate(1, 2, 3)
  rotate(90, {1, 0, 0})
  rotate(90, {0, 0, 1})
  local placed = place(cube(1))
pop()
local same = cube(1):rotate_about(90, {0, 0, 1}, {0, 0, 0})
                    :rotate_about(90, {1, 0, 0}, {0, 0, 0}):translate(1, 2, 3)
assert(placed.transform == same.transform)
local m = matrix.translate(1, 2, 3) * matrix.rotate(90, {1, 0, 0}) * matrix.rotate(90, {0, 0, 1})
local p = m:apply{1, 0, 0}
assert(math.abs(p[1] - 1) < 1e-12 and math.abs(p[2] - 2) < 1e-12 and math.abs(p[3] - 4) < 1e-12)
return same
