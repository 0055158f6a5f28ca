local side, levels = 27, 3
local bars = {}
for level = 1, levels do
  local s = side / 3 ^ level
  local n = 3 ^ (level - 1)
  for i = 0, n - 1 do
    for j = 0, n - 1 do
      local a, b = (3 * i + 1) * s, (3 * j + 1) * s
      bars[#bars + 1] = cube{s, s, side + 2}:translate(a, b, -1)
      bars[#bars + 1] = cube{s, side + 2, s}:translate(a, -1, b)
      bars[#bars + 1] = cube{side + 2, s, s}:translate(-1, a, b)
    end
  end
end
local sponge = difference{cube(side), table.unpack(bars)}
return sponge
