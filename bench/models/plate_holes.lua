-- A 100×100×5 plate minus 100 cylinders r = 3, fn = 32.
local holes = {}
for i = 0, 9 do
  for j = 0, 9 do
    holes[#holes + 1] = cylinder{r = 3, h = 20, fn = 32}:translate(10 * i + 5, 10 * j + 5, -5)
  end
end
return difference{cube{100, 100, 5}, table.unpack(holes)}
