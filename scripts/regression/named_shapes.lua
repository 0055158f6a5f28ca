-- ... or a table of named shapes.
return {base = cube{6, 6, 1}, peg = cylinder{h = 4, r = 1, fn = 12}:translate(3, 3, 1)}
