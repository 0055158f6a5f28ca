-- keyframes: a bar turned and moved through three keys; s:place(k:at(t))
-- puts copies at five times. Halfway between the keys' 0° and 180° about z
-- the record turns 90°, and scale grows geometrically (1 -> 4 gives 2).
local bar = cube{10, 2, 2}:with_center(5, 1, 1)
local k = keyframes{
  {t = 0, bar},
  {t = 0.5, bar:translate(0, 30, 0):rotate(180, {0, 0, 1})},
  {t = 1, bar:translate(0, 60, 0):rotate(180, {0, 0, 1}):scale(4, 1, 1)},
}
local mid = k:at(0.25)
assert(math.abs(mid.angle - 90) < 1e-9 and math.abs(mid.axis[3] - 1) < 1e-12, tostring(mid))
assert(math.abs(mid.translate[2] - 15) < 1e-12)
assert(math.abs(k:at(0.75).scale[1] - 2) < 1e-12)
local r = transform.lerp(bar, bar:rotate(180, {0, 0, 1}), 0.5)
assert(math.abs(r.angle - 90) < 1e-12)
assert(r == bar.transform:interpolate(bar:rotate(180, {0, 0, 1}).transform, 0.5))
local copies = {}
for i = 0, 4 do copies[#copies + 1] = bar:place(k:at(i / 4)) end
local u = union(copies)
-- Five bars 10×2×2, the last two stretched to 20 and 40 long, none overlapping.
expect(u):volume(40 * 3 + 80 + 160, 1e-9):manifold()
return u
