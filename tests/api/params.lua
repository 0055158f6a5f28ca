-- docs/API.md, "Parameters, output, tests": param() with -D overrides (CTest
-- runs this with -D teeth=40 -D expect_teeth=40 -o DIR/), export() into the
-- output folder, and a table of named shapes as the result.
local teeth = param("teeth", 20, "number of teeth")
local expected = param("expect_teeth", 20, "what the test passes as teeth")
assert(teeth == expected, "teeth " .. teeth .. ", expected " .. expected)
local size = param("size", {10, 10, 2}, "plate size")
local label = param("label", "plate", "a name")
local hollow = param("hollow", false, "cut a pocket")
assert(type(label) == "string" and type(hollow) == "boolean" and #size == 3, "param types")
local plate = cube(size):name(label)
if hollow then plate = plate - cube{size[1] - 2, size[2] - 2, size[3]}:translate(1, 1, 1) end
export(plate, "exported_plate.stl")
export(plate:translate(0, 0, 10), "sub/exported_plate.obj")
export(plate, "exported_plate.off")
print("teeth", teeth)
expect(plate):manifold():genus(0):bounds({0, 0, 0}, size, 0)
expect(plate):volume(hollow and 200 - 8 * 8 * 1 or 200, 1e-12)
return {plate = plate, peg = cylinder{h = teeth / 10, r = 1}:translate(20, 0, 0)}
