-- docs/API.md, "Matrices, the matrix stack, quaternions", and the origin
-- paper's claim: the three transform styles give bit-identical records for
-- the same steps (random sequences, generated here).
local function near(got, want, tol, what)
  assert(math.abs(got - want) <= (tol or 1e-12) * math.max(1, math.abs(want)),
         string.format("%s: got %.17g, expected %.17g", what, got, want))
end

local m = matrix.translate(1, 2, 3) * matrix.rotate(90, {0, 0, 1}) * matrix.scale(2)
local p = m:apply{1, 0, 0}  -- scale, then rotate, then translate
near(p[1], 1, 1e-12, "apply x") near(p[2], 4, 1e-12, "apply y") near(p[3], 3, 1e-12, "apply z")
local back = m:inverse():apply(p)
near(back[1], 1, 1e-12, "inverse") near(back[2], 0, 1e-12, "inverse y")
assert(m[1][4] == 1 and m[3][4] == 3, "m[row][col]")
assert(matrix.identity() == matrix.new{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}, "new == identity")
near(matrix.mirror{1, 0, 0}:apply{2, 3, 4}[1], -2, 0, "matrix.mirror")
assert(matrix.rotate{x = 90}:apply{0, 1, 0}[3] > 0.999999, "matrix.rotate Euler")
assert(tostring(matrix.scale(2)):find("2", 1, true), "matrix tostring")

local q = quat.axis_angle(90, {0, 0, 1})
local r = quat.axis_angle(90, {1, 0, 0}) * q  -- first q, then the x rotation
local angle, axis = r:axis_angle()
near(angle, 120, 1e-12, "quat product angle")
near(axis[1], 1 / math.sqrt(3), 1e-12, "quat product axis")
local mid = quat.slerp(q, r, 0.5)
near(q.w * q.w + q.z * q.z, 1, 1e-15, "unit quaternion fields")
local a_mid = mid:axis_angle()
assert(a_mid > 0 and a_mid < 120, "slerp in between: " .. a_mid)
local v = q:rotate{1, 0, 0}
near(v[2], 1, 1e-15, "q:rotate")
assert(q:conjugate() * q == quat.identity(), "conjugate")
assert(tostring(q):find("quat(0.707107", 1, true), "quat tostring " .. tostring(q))

-- the implicit stack
push()
translate(10, 0, 0)
rotate(90, {0, 0, 1})
local placed = place(cube(1))
push()
scale(2)
near(place(cube(1)):volume(), 8, 1e-12, "nested push")
pop()
pop()
local b = placed:bounds()
near(b.min[1], 9, 1e-12, "stack: rotate acts first, then translate")
near(b.max[2], 1, 1e-12, "stack y")
near(place(cube(1)):bounds().min[1], 0, 0, "pop restores")
push() mirror{1, 0, 0} near(place(cube(1)):bounds().min[1], -1, 0, "stack mirror") pop()
push() multmatrix(matrix.translate(0, 0, 5)) near(place(cube(1)):bounds().min[3], 5, 0, "stack multmatrix") pop()
push() rotate{z = 90} near(place(cube(1)):bounds().min[1], -1, 1e-12, "stack Euler") pop()

-- three styles, one record: random sequences of steps
local rng = 12345
local function rand()  -- a small LCG so every run sees the same sequences
  rng = (rng * 1103515245 + 12345) % 2147483648
  return rng / 2147483648
end
local function random_step()
  local kind = math.floor(rand() * 3)
  if kind == 0 then
    return "translate", {rand() * 20 - 10, rand() * 20 - 10, rand() * 20 - 10}
  elseif kind == 1 then
    return "rotate", {rand() * 360 - 180, {rand() - 0.5, rand() - 0.5, rand() + 0.1}}
  end
  local k = 0.5 + rand() * 2
  return "scale", {k}
end
local same = 0
for n = 1, 300 do
  local steps = {}
  for i = 1, 1 + math.floor(rand() * 6) do
    local kind, args = random_step()
    steps[i] = {kind, args}
  end
  -- explicit matrices: the last step multiplies on the left
  local mx = matrix.identity()
  for _, s in ipairs(steps) do
    local kind, a = s[1], s[2]
    local step = kind == "translate" and matrix.translate(a) or kind == "rotate" and
                 matrix.rotate(a[1], a[2]) or matrix.scale(a[1])
    mx = step * mx
  end
  local explicit = cube(1):multmatrix(mx)
  -- the matrix stack: the last call acts first, so replay in reverse
  push()
  for i = #steps, 1, -1 do
    local kind, a = steps[i][1], steps[i][2]
    if kind == "translate" then translate(a) elseif kind == "rotate" then rotate(a[1], a[2])
    else scale(a[1]) end
  end
  local stacked = place(cube(1))
  pop()
  -- object records: world-frame functions in order
  local object = cube(1)
  for _, s in ipairs(steps) do
    local kind, a = s[1], s[2]
    if kind == "translate" then object = translate(a, object)
    elseif kind == "rotate" then object = rotate(a[1], a[2], object)
    else object = scale({a[1], a[1], a[1]}, object) end
  end
  assert(explicit.transform == stacked.transform and stacked.transform == object.transform,
         "sequence " .. n .. ": records differ")
  assert(tostring(explicit) == tostring(object), "sequence " .. n .. ": " .. tostring(explicit))
  same = same + 1
end
assert(same == 300, "all sequences compared")
return placed
