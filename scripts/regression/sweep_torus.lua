-- sweep: a circle of radius 2 swept round a closed circle of radius 10 with
-- rotation-minimising frames is rotate_extrude's ring: Pappus for the
-- polygonal sweep, V = m sin(2π/m) R A, genus 1.
local m, n, R, r = 96, 32, 10, 2
local path = {}
for i = 0, m - 1 do
  local a = 2 * math.pi * i / m
  path[#path + 1] = {R * math.cos(a), R * math.sin(a), 0}
end
local tube = sweep{profile = circle{r = r, fn = n}, path = path, closed = true}
local area = n / 2 * r * r * math.sin(2 * math.pi / n)
expect(tube):volume(m * math.sin(2 * math.pi / m) * R * area, 1e-9):genus(1):manifold()
local ring = circle{r = r, fn = n, center = {R, 0}}:rotate_extrude{fn = m}
expect(tube):volume(ring:volume(), 1e-9)
return tube
