-- an imported mesh used in a boolean.
local p = import("data/pyramid.off")
return p - cube{2, 2, 10}:translate(3, 3, -1)
