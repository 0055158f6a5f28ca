-- Iterated CSG: a 60×60×20 box minus 200 cylinders (r = 2, h = 80, fn = 24,
-- centered), subtracted one at a time, each result evaluated (s:volume())
-- before the next, so the chain is 200 pairwise differences, not one
-- planned n-ary one. Cylinder n is tilted 8 + (37n mod 17) degrees about
-- its own axis (1 + n mod 5, (3n mod 7) - 3, (n mod 3) - 1) and stands at
-- point (i, j) of a 20×10 grid (spacing 3 by 6) in the box's middle plane:
-- each one crosses the box top to bottom and meets only a few earlier ones,
-- so the work per step, and its time, should stay flat.
-- bench/peers/models/diff_chain.mjs prints Manifold's per-step times; the
-- sandbox has no clock for Versor's.
local s = cube{60, 60, 20}
for n = 0, 199 do
  local i, j = n % 20, n // 20
  local angle = 8 + 37 * n % 17
  local axis = {1 + n % 5, 3 * n % 7 - 3, n % 3 - 1}
  local c = cylinder{r = 2, h = 80, fn = 24, center = true}:rotate(angle, axis)
  s = s - c:translate(1.5 + 3 * i, 3 + 6 * j, 10)
  s:volume()
end
return s
