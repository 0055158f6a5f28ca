-- Nested push/pop: a ring of blocks.
local parts = {}
push()
  translate(0, 0, 1)
  for i = 0, 5 do
    push()
      rotate(60 * i, {0, 0, 1})
      translate(8, 0, 0)
      parts[#parts + 1] = place(cube{2, 2, 2})
    pop()
  end
pop()
return union(parts)
