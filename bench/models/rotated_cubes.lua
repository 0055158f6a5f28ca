-- 512 cubes on an 8×8×8 grid, each turned a little differently, touching
-- their neighbours' volumes.
local parts = {}
for i = 0, 7 do
  for j = 0, 7 do
    for k = 0, 7 do
      parts[#parts + 1] = cube(10, true):rotate(7 * i + 3 * j + k, {1, 2, 3}):translate(9 * i, 9 * j, 9 * k)
    end
  end
end
return union(parts)
