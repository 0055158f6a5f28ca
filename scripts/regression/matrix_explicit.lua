-- Explicit matrices (the paper's first style): the right factor acts first.
local m = matrix.translate(10, 0, 0) * matrix.rotate(90, {0, 0, 1}) * matrix.scale(2)
local s = cube{2, 1, 1}:multmatrix(m)
expect(s):bounds({8, 0, 0}, {10, 4, 2}, 1e-9):volume(16, 1e-9)
return s
