-- A plate whose round hole touches its edge at one point (the 32-gon's
-- lowest corner lies on y = 0): the 2D difference opens the hole into a bay
-- there, and the STL admesh reads keeps the two corners of the opening apart.
local n = 32
local gon = 0.5 * n * 2 * 2 * math.sin(2 * math.pi / n)
local outline = square(10) - circle{r = 2, fn = n}:translate(5, 2)
assert(math.abs(outline:area() - (100 - gon)) < 1e-5, outline:area())
local plate = outline:linear_extrude{height = 3}
assert(plate:is_manifold() and plate:genus() == 0)
return plate
