-- minkowski of two non-convex solids: a square frame (genus 1) and an L
-- prism. Their box decompositions give the sum as a union of box sums: 59
-- unit cells of the 8×8 square, a 2×2 hole left, height 2.
local l = union{cube{2, 1, 1}, cube{1, 2, 1}}
local frame = difference{cube{6, 6, 1}, cube{4, 4, 3}:translate(1, 1, -1)}
local m = minkowski{frame, l}
expect(m):volume(59 * 2, 1e-9):bounds({0, 0, 0}, {8, 8, 2}):genus(1):manifold()
return m
