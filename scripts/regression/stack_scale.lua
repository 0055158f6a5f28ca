-- scale() on the stack.
push()
  scale(2)
  local s = place(cube(1))
pop()
expect(s):volume(8, 1e-9)
return s
