-- import of a binary STL (corners welded back into a closed mesh).
local w = import("data/wedge.stl")
expect(w):volume(10 * 5 * 4 / 2, 1e-4):genus(0)
return w
