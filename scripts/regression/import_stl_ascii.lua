-- import of an ASCII STL.
local b = import("data/ball_ascii.stl")
expect(b):manifold():genus(0)
return b
