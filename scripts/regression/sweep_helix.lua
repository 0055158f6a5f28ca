-- sweep along a helix: a square 1×1 round 3 turns of radius 5, pitch 3,
-- framed by rotation-minimising frames; its volume is area × path length
-- to the discretisation (a tube's volume is area × the length of its centre line).
local path = helix{r = 5, pitch = 3, turns = 3, fn = 64}
local tube = sweep{profile = square{size = {1, 1}, center = true}, path = path, frames = "rmf"}
local len = 0
for i = 2, #path do
  local a, b = path[i - 1], path[i]
  len = len + math.sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2 + (a[3] - b[3]) ^ 2)
end
expect(tube):volume(len, 0.01 * len):genus(0):manifold()
return tube
