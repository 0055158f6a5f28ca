-- A large binary STL: big.stl, which bench/limits.sh writes beside a copy
-- of this script first (big_stl.lua).
return import("big.stl")
