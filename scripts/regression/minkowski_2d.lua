-- 2D minkowski: an L outline grown by a square (box decomposition: the L's
-- two rectangles each grow by 1, 3·2 + 2·3 − 2·2 = 8), and a square
-- rounded by a 32-gon (area s² + 4s·r + |gon| for a convex gon of width 2r).
local l = square{2, 1} + square{1, 2}
local grown = minkowski{l, square(1)}
expect(grown:linear_extrude{height = 1}):volume(8, 1e-9)
local gon = 0.5 * 32 * math.sin(2 * math.pi / 32)
local rounded = minkowski{square(2), circle{r = 1, fn = 32}}
assert(math.abs(rounded:area() - (4 + 8 + gon)) < 1e-5, rounded:area())
return rounded:linear_extrude{height = 2}
