-- OpenSCAD's world-frame translate(v, s).
local s = translate({5, 0, 0}, cube(1))
expect(s):bounds({5, 0, 0}, {6, 1, 1})
return s
