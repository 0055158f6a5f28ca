-- import of a 3MF file: a list of its parts (shapes, in file order).
local parts = import("data/peg.3mf")
assert(#parts == 1, #parts)
expect(parts[1]):manifold():genus(0):volume(30, 1e-4):bounds({0, 0, 0}, {5, 4, 4}, 1e-6)
return parts[1]
