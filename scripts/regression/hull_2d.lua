-- hull of 2D shapes is 2D (as OpenSCAD): two discs joined by tangents, with
-- area r1²(π/2 + α) + r2²(π/2 − α) + (r1 + r2) L for the true circles
-- (sin α = (r1 − r2)/d, L = √(d² − (r1 − r2)²)); the inscribed 90-gons lie
-- within 0.5 of it. Extruded to 2 for the regression mesh.
local h = hull{circle{r = 5, fn = 90}, circle{r = 3, fn = 90}:translate(20, 0)}
local al, L = math.asin(2 / 20), math.sqrt(400 - 4)
local discs = 25 * (math.pi / 2 + al) + 9 * (math.pi / 2 - al) + 8 * L
expect(h):area(discs, 0.5)
local sq = hull{square{10, 10}, square{10, 10}:translate(20, 5)}
expect(sq):area(350, 1e-9)
return h:linear_extrude{height = 2}
