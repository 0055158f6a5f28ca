-- linear_extrude with twist and scale: closed and manifold.
local star = {}
for i = 0, 9 do
  local r = (i % 2 == 0) and 20 or 12
  local a = math.rad(36 * i)
  star[#star + 1] = {r * math.cos(a), r * math.sin(a)}
end
local v = polygon{points = star}:linear_extrude{height = 60, twist = 120, slices = 60, scale = 0.6}
assert(v:is_manifold() and v:genus() == 0)
return v
