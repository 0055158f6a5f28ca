-- union{...} of many: combined in a balanced tree.
local parts = {}
for i = 0, 5 do parts[#parts + 1] = cube{4, 4, 4}:translate(3 * i, 0, 0) end
local u = union(parts)
expect(u):volume(4 * 4 * (4 + 5 * 3), 1e-9)
return u
