---@meta versor
-- LuaLS annotations for the Versor modeling API (docs/API.md is the
-- contract). Point your editor at this file, e.g. in .luarc.json:
--   { "workspace.library": ["/path/to/versor/lua/versor.d.lua"] }
-- tests/lua_test.cpp checks that every global, method and library function
-- the `versor` command binds has an entry here.

---@alias Vec2 number[]  {x, y}
---@alias Vec3 number[]  {x, y, z} (z may be omitted: 0)
---@alias ColorSpec string|number[]  CSS name, "#rrggbb[aa]", or {r, g, b[, a]} in 0..1
---@alias Rotation number|Quat|{x?: number, y?: number, z?: number}|number[]

---@class Resolution
---@field fn? number segments of a full circle (0: use fa/fs/tol)
---@field fa? number minimum angle per segment, degrees (default 12)
---@field fs? number minimum segment length (default 2)
---@field tol? number maximum chord error (overrides fa/fs)

---@class Bounds
---@field min Vec3
---@field max Vec3

---@class Shape
---@field transform Transform read-only copy of the record
local Shape = {}

---@class Transform
---@field translate Vec3
---@field scale Vec3
---@field angle number degrees
---@field axis Vec3 unit axis
---@field center Vec3
---@field quaternion number[] {w, x, y, z}
local Transform = {}

---@class Quat
---@field w number
---@field x number
---@field y number
---@field z number
local Quat = {}

---@class Matrix
local Matrix = {}

-- ---- 2D shapes ---------------------------------------------------------------

---@param args number|{r?: number, d?: number, fn?: number, fa?: number, fs?: number, tol?: number, center?: Vec2, fit?: "inner"|"outer"}
---@return Shape
function circle(args) end

---@param args number|number[]|{size?: number|Vec2, center?: boolean}
---@param center? boolean
---@return Shape
function square(args, center) end

---@param args {points: Vec2[], paths?: integer[][]}|Vec2[]
---@return Shape
function polygon(args) end

-- ---- OpenSCAD staples: text, projection, resize, require (issue 15) -----------

---Text as a 2D shape (FreeType, HarfBuzz, fontconfig). size is roughly the
---capital height (the em square is size / 0.72); font is a fontconfig name
---("Liberation Sans:style=Bold"); holes (o, e, 8) are holes.
---@param args string|{[1]: string, text?: string, size?: number, font?: string, halign?: "left"|"center"|"right", valign?: "baseline"|"top"|"center"|"bottom", spacing?: number, direction?: "ltr"|"rtl"|"ttb"|"btt", language?: string, script?: string, fn?: number, fa?: number, fs?: number, tol?: number}
---@return Shape
function text(args) end

---The font families fontconfig finds, sorted.
---@return string[]
function font_list() end

---A solid's shadow on z = 0, or (cut = true) its section by z = 0, as a 2D shape.
---@param args {[1]: Shape, cut?: boolean}
---@return Shape
function projection(args) end

---OpenSCAD's resize: scaled about the origin to the new bounding-box size;
---0 keeps an extent, or with auto scales it by the largest given size's factor.
---@param args {[1]: Shape, [2]?: Vec3|Vec2, newsize?: Vec3|Vec2, auto?: boolean|boolean[]}
---@return Shape
function resize(args) end

---OpenSCAD's surface(): a heightmap as a closed solid, grid points 1 apart; a
---PNG's height is 100 x luminance (top row at the largest y), a text file is
---rows of numbers (first line at y = 0); the bottom is at min(0, lowest - 1).
---@param args {file: string, center?: boolean, invert?: boolean, scale?: number|Vec3}
---@return Shape
function surface(args) end

---Loads a Lua source module once per run: "lib.gears" is lib/gears.lua in the
---script's folder, a --lib folder or a VERSOR_PATH folder (searched in that order).
---@param name string
---@return any
function require(name) end

-- ---- 3D shapes ---------------------------------------------------------------

---@param args number|number[]|{size?: number|Vec3, center?: boolean}
---@param center? boolean
---@return Shape
function cube(args, center) end

---@param args number|{r?: number, d?: number, fn?: number, fa?: number, fs?: number, tol?: number}
---@return Shape
function sphere(args) end

---@param args number|{h?: number, r?: number, r1?: number, r2?: number, d?: number, d1?: number, d2?: number, center?: boolean, fn?: number, fa?: number, fs?: number, tol?: number}
---@param r1? number
---@param r2? number
---@param center? boolean
---@return Shape
function cylinder(args, r1, r2, center) end

---@param args number|{R: number, r: number, fn?: number, fa?: number, fs?: number, tol?: number}
---@param r? number
---@return Shape
function torus(args, r) end

---@param args {points: Vec3[], faces: integer[][]} 1-based indices, outward counter-clockwise
---@return Shape
function polyhedron(args) end

---Reads STL, OFF, OBJ or 3MF (a list of parts), relative to the script's folder;
---SVG and DXF give a 2D shape (options: layer = a DXF layer; fn, fa, fs, tol for curves).
---@param path string|{[1]: string, layer?: string, fn?: number, fa?: number, fs?: number, tol?: number}
---@param options? {layer?: string, fn?: number, fa?: number, fs?: number, tol?: number}
---@return Shape
function import(path, options) end

---@param args Resolution
function defaults(args) end

-- ---- booleans and operations -------------------------------------------------

---Lists inside the list are flattened: union{a, {b, c}}.
---@param ... Shape|Shape[]
---@return Shape
function union(...) end

---The first shape minus all the others.
---@param ... Shape|Shape[]
---@return Shape
function difference(...) end

---@param ... Shape|Shape[]
---@return Shape
function intersection(...) end

---Convex hull of shapes and points.
---@param ... Shape|Vec3|(Shape|Vec3)[]
---@return Shape
function hull(...) end

---@param ... Shape|Shape[]
---@return Shape
function minkowski(...) end

---@param args {[1]: Shape, r?: number, delta?: number, chamfer?: boolean, fn?: number, fa?: number, fs?: number, tol?: number}
---@return Shape
function offset(args) end

-- ---- world-frame (OpenSCAD) and matrix-stack forms -----------------------------

---translate(v, s) returns the moved shape; translate(x, y, z) alone multiplies the current stack matrix.
---@param v Vec3|number
---@param s? Shape|number
---@param z? number
---@return Shape?
function translate(v, s, z) end

---rotate(angle, axis, s), rotate({x, y, z}, s) or, without a shape, the stack form.
---@param a Rotation
---@param axis? Vec3|Shape
---@param s? Shape
---@return Shape?
function rotate(a, axis, s) end

---@param k number|Vec3
---@param s? Shape|number
---@param z? number
---@return Shape?
function scale(k, s, z) end

---@param normal Vec3
---@param s? Shape
---@return Shape?
function mirror(normal, s) end

---@param m Matrix|number[][]
---@param s? Shape
---@return Shape?
function multmatrix(m, s) end

---color(c, s) or color("red", 0.5, s).
---@param c ColorSpec
---@param alpha_or_shape number|Shape
---@param s? Shape
---@return Shape
function color(c, alpha_or_shape, s) end

---Saves the current matrix of the implicit stack (as glPushMatrix).
function push() end

---Restores the matrix saved by the matching push().
function pop() end

---The shape under the current matrix of the stack.
---@param s Shape
---@return Shape
function place(s) end

-- ---- parameters and output -----------------------------------------------------

---A parameter the command line may override with -D name=value.
---@generic T
---@param name string
---@param default T number, boolean, string or vector
---@param help? string
---@return T
function param(name, default, help) end

---Writes a shape now, inside the output folder; the format follows the extension
---(.stl, .off, .obj, .3mf, or .png for a picture drawn with the -o picture options).
---@param s Shape
---@param path string
function export(s, path) end

-- ---- regression tests (versor test) ---------------------------------------------

---Checks on a shape that raise "file.lua:LINE: expect: ..." when they fail;
---each returns the expectation, so they chain. A tolerance left out is one
---part in 10^9 of the expected value.
---@class Expectation
local Expectation = {}

---@param s Shape
---@return Expectation
function expect(s) end

---@param v number
---@param tol? number absolute
---@return Expectation
function Expectation:volume(v, tol) end

---@param a number
---@param tol? number absolute
---@return Expectation
function Expectation:area(a, tol) end

---@param min Vec3
---@param max Vec3
---@param tol? number absolute, each coordinate
---@return Expectation
function Expectation:bounds(min, max, tol) end

---@return Expectation
function Expectation:manifold() end

---@param g integer
---@return Expectation
function Expectation:genus(g) end

---@param lo integer
---@param hi? integer default lo
---@return Expectation
function Expectation:triangles(lo, hi) end

---This script's comparison tolerances in versor test (models/README.md).
---@param t {volume?: number, area?: number, bounds?: number, triangles?: number, hausdorff?: number}
function tolerance(t) end

-- ---- shape methods -------------------------------------------------------------

---@param x number|Vec3
---@param y? number
---@param z? number
---@return Shape
function Shape:translate(x, y, z) end

---Spins the shape about its record center.
---@param a Rotation
---@param axis? Vec3
---@return Shape
function Shape:rotate(a, axis) end

---@param a Rotation
---@param axis_or_pivot Vec3
---@param pivot? Vec3
---@return Shape
function Shape:rotate_about(a, axis_or_pivot, pivot) end

---In the shape's own frame, about its center.
---@param x number|Vec3
---@param y? number
---@param z? number
---@return Shape
function Shape:scale(x, y, z) end

---@param x number|Vec3
---@param y? number
---@param z? number
---@return Shape
function Shape:with_center(x, y, z) end

---@param normal Vec3|number
---@param ny? number
---@param nz? number
---@return Shape
function Shape:mirror(normal, ny, nz) end

---@param m Matrix|number[][]
---@return Shape
function Shape:multmatrix(m) end

---With an argument, a coloured copy; without, the colour {r, g, b, a} or nil.
---@param c? ColorSpec
---@param alpha? number
---@return Shape|number[]|nil
function Shape:color(c, alpha) end

---With an argument, a named copy; without, the name ("" when none).
---@param name? string
---@return Shape|string
function Shape:name(name) end

---scale = 0 extrudes to a point, {0, 1} or {1, 0} to an edge.
---@param args number|{height: number, twist?: number, slices?: integer, scale?: number|Vec2, center?: boolean, fn?: number, fa?: number, fs?: number, tol?: number}
---@return Shape
function Shape:linear_extrude(args) end

---@param args? number|{angle?: number, fn?: number, fa?: number, fs?: number, tol?: number}
---@return Shape
function Shape:rotate_extrude(args) end

---@param args {r?: number, delta?: number, chamfer?: boolean, fn?: number, fa?: number, fs?: number, tol?: number}
---@return Shape
function Shape:offset(args) end

---OpenSCAD's resize (see resize).
---@param size Vec3|Vec2|{newsize?: Vec3|Vec2, auto?: boolean|boolean[]}
---@param auto? boolean|boolean[]
---@return Shape
function Shape:resize(size, auto) end

---The shadow on z = 0, or with cut its section by z = 0 (see projection).
---@param cut? boolean|{cut?: boolean}
---@return Shape
function Shape:projection(cut) end

---@return number
function Shape:volume() end

---@return number
function Shape:area() end

---@return Bounds
function Shape:bounds() end

---@return integer
function Shape:triangles() end

---@return integer
function Shape:genus() end

--- Closed, each edge shared by two triangles of opposite orientation, one fan
--- around every vertex (false where solids touch at a point only).
---@return boolean
function Shape:is_manifold() end

-- ---- mesh operations (lua/bind_meshops.cpp) ------------------------------------------

---Loop (triangles ×4 a step), √3 (×3) or Catmull–Clark (on the polygon form).
---@param args? {method?: "loop"|"sqrt3"|"catmull_clark", iterations?: integer}
---@return Shape
function Shape:subdivide(args) end

---Quadric edge collapses down to `faces` triangles or `ratio` of them; never
---flips a face or breaks the manifold. max_error (model units) stops it early.
---@param args {faces?: integer, ratio?: number, max_error?: number, max_normal_deviation?: number}
---@return Shape
function Shape:decimate(args) end

---Taubin λ|μ smoothing; keep_volume (default true) scales back to the volume.
---@param args? {iterations?: integer, lambda?: number, mu?: number, keep_volume?: boolean}
---@return Shape
function Shape:smooth(args) end

---@class RepairReport
---@field welded_vertices integer
---@field degenerate_faces integer
---@field duplicate_faces integer
---@field flipped_faces integer
---@field holes_filled integer
---@field fill_triangles integer
---@field removed_vertices integer
---@field changed boolean
---@field description string

---@param args? {weld_tolerance?: number, max_hole_edges?: integer}
---@return Shape, RepairReport
function Shape:repair(args) end

---A mesh file import() would refuse (open, flipped, unwelded...), read like
---import() and repaired; "beyond repair" errors say why not.
---@param path string
---@param args? {weld_tolerance?: number, max_hole_edges?: integer}
---@return Shape, RepairReport
function repair_import(path, args) end

-- ---- records, quaternions, matrices -----------------------------------------------

---@return Matrix
function Transform:matrix() end

quat = {}

---@param angle number degrees
---@param axis Vec3
---@return Quat
function quat.axis_angle(angle, axis) end

---@return Quat
function quat.identity() end

---@param a Quat
---@param b Quat
---@param t number 0..1
---@return Quat
function quat.slerp(a, b, t) end

---@return number angle degrees
---@return Vec3 axis
function Quat:axis_angle() end

---@param v Vec3
---@return Vec3
function Quat:rotate(v) end

---@return Quat
function Quat:conjugate() end

matrix = {}

---@param x number|Vec3
---@param y? number
---@param z? number
---@return Matrix
function matrix.translate(x, y, z) end

---@param a Rotation
---@param axis? Vec3
---@return Matrix
function matrix.rotate(a, axis) end

---@param x number|Vec3
---@param y? number
---@param z? number
---@return Matrix
function matrix.scale(x, y, z) end

---@return Matrix
function matrix.identity() end

---@param normal Vec3|number
---@param ny? number
---@param nz? number
---@return Matrix
function matrix.mirror(normal, ny, nz) end

---@param rows number[][] 3 or 4 rows of 4 numbers
---@return Matrix
function matrix.new(rows) end

---@param p Vec3
---@return Vec3
function Matrix:apply(p) end

---@return Matrix
function Matrix:inverse() end

-- ---- continuous transformations: motion, keyframes, sweeps, helices, frames ------

---@class Keyframes
local Keyframes = {}

transform = {}

---The record a fraction t of the way from a to b: translation and center
---linearly, scale geometrically, rotation by slerp on the shortest arc;
---exactly a at 0 and b at 1. Shapes stand for their records.
---@param a Transform|Shape
---@param b Transform|Shape
---@param t number
---@return Transform
function transform.lerp(a, b, t) end

---A record from its fields (defaults: the identity).
---@param args? {translate?: Vec3, scale?: number|Vec3, rotate?: Quat|{[1]: number, [2]: Vec3}|{x?: number, y?: number, z?: number}, center?: Vec3}
---@return Transform
function transform.new(args) end

---@param b Transform|Shape
---@param t number
---@return Transform
function Transform:interpolate(b, t) end

---Keys {t = time, shape or record}, times increasing; smooth = true blends
---rotations by squad and translation and log-scale by cubic Hermite curves
---(continuous velocity through the keys).
---@param keys table
---@return Keyframes
function keyframes(keys) end

---The record at time t (the first key's before it, the last's after it).
---@param t number
---@return Transform
function Keyframes:at(t) end

---The shape moved by a record (after its own); a shape whose record does not
---move it takes the record itself.
---@param record Transform|Shape
---@return Shape
function Shape:place(record) end

---A 2D profile swept along a path of points: frames "rmf" (rotation-minimising,
---double reflection; default), "frenet" or "fixed"; twist in degrees and scale
---over the path by arc length; closed = true joins the ends without a seam.
---@param args {profile: Shape, path: Vec3[], frames?: "rmf"|"frenet"|"fixed", twist?: number, scale?: number|number[], closed?: boolean}
---@return Shape
function sweep(args) end

---The points of a helix from (r, 0, 0) rising pitch per turn (right-handed
---unless left = true); segments per turn as a circle of radius r.
---@param args {r?: number, d?: number, pitch: number, turns?: number, height?: number, left?: boolean, fn?: number, fa?: number, fs?: number, tol?: number}
---@return Vec3[]
function helix(args) end

---The animation time: param("t", 0); `versor --frames N` sets it to i/N in frame i.
---@return number
function time() end
