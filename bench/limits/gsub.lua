-- One gsub whose pattern backtracks 2^30 times (one C call in Lua's own string library).
local s = string.rep("a", 30)
s = s:gsub(string.rep("a?", 30) .. string.rep("a", 30) .. "b", "")
return cube(1)
