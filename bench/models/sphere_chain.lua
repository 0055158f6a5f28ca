-- sphere_grid's 64 spheres joined as a script often does, one `+` at a
-- time: ((s1 + s2) + s3) + ... The nested unions are planned as one.
local acc
for i = 0, 3 do
  for j = 0, 3 do
    for k = 0, 3 do
      local s = sphere{r = 10, fn = 32}:translate(15 * i, 15 * j, 15 * k)
      acc = acc and acc + s or s
    end
  end
end
return acc
