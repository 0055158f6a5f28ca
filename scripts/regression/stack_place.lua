-- The implicit matrix stack: push, translate, rotate, place, pop.
push()
  translate(10, 0, 0)
  rotate(90, {0, 0, 1})
  local a = place(cube{4, 2, 1})
pop()
expect(a):bounds({8, 0, 0}, {10, 4, 1}, 1e-9)
return a
