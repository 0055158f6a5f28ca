-- A name tag (or a key ring tag): a rounded plate with a hole for the ring
-- and raised block letters. The letters come from a small 5 × 7 pixel font
-- defined below; each letter is the 2D union of its pixels (slightly
-- overlapping, so pixels that touch only at a corner still join), and the
-- whole text is extruded once and united with the plate.
--
--   versor scripts/examples/name_tag.lua -o tag.stl -D text=ANNA

local text = param("text", "VERSOR", "the text, in capitals (A-Z, 0-9, space)")
local pixel = param("pixel", 1.4, "size of one font pixel in mm")
local plate_t = param("plate_t", 2, "plate thickness in mm")
local raise = param("raise", 1, "height of the letters above the plate in mm")
local margin = param("margin", 4, "plate margin around the text in mm")
local hole_d = param("hole_d", 5, "key ring hole diameter in mm")

-- 5 × 7 font, top row first.
local font = {
  A = {".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"},
  B = {"####.", "#...#", "#...#", "####.", "#...#", "#...#", "####."},
  C = {".####", "#....", "#....", "#....", "#....", "#....", ".####"},
  D = {"####.", "#...#", "#...#", "#...#", "#...#", "#...#", "####."},
  E = {"#####", "#....", "#....", "####.", "#....", "#....", "#####"},
  F = {"#####", "#....", "#....", "####.", "#....", "#....", "#...."},
  G = {".####", "#....", "#....", "#.###", "#...#", "#...#", ".###."},
  H = {"#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"},
  I = {"#####", "..#..", "..#..", "..#..", "..#..", "..#..", "#####"},
  J = {"..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.."},
  K = {"#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#"},
  L = {"#....", "#....", "#....", "#....", "#....", "#....", "#####"},
  M = {"#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#"},
  N = {"#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#", "#...#"},
  O = {".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."},
  P = {"####.", "#...#", "#...#", "####.", "#....", "#....", "#...."},
  Q = {".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#"},
  R = {"####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#"},
  S = {".####", "#....", "#....", ".###.", "....#", "....#", "####."},
  T = {"#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."},
  U = {"#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."},
  V = {"#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#.."},
  W = {"#...#", "#...#", "#...#", "#.#.#", "#.#.#", "##.##", "#...#"},
  X = {"#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"},
  Y = {"#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."},
  Z = {"#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"},
  ["0"] = {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."},
  ["1"] = {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."},
  ["2"] = {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"},
  ["3"] = {"####.", "....#", "....#", ".###.", "....#", "....#", "####."},
  ["4"] = {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."},
  ["5"] = {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."},
  ["6"] = {".###.", "#....", "#....", "####.", "#...#", "#...#", ".###."},
  ["7"] = {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."},
  ["8"] = {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."},
  ["9"] = {".###.", "#...#", "#...#", ".####", "....#", "....#", ".###."},
}

-- One letter as a 2D region, its lower left corner at (x0, 0).
local grow = 0.04 * pixel  -- overlap between neighbouring pixels
local function letter(ch, x0)
  local rows = font[ch]
  if not rows then error("name_tag: no glyph for '" .. ch .. "' (use A-Z, 0-9, space)", 2) end
  local pixels = {}
  for row, line in ipairs(rows) do
    for col = 1, #line do
      if line:sub(col, col) == "#" then
        pixels[#pixels + 1] = square{pixel + 2 * grow, pixel + 2 * grow}
          :translate(x0 + (col - 1) * pixel - grow, (7 - row) * pixel - grow, 0)
      end
    end
  end
  return union(pixels)
end

local glyphs = {}
local advance = 6 * pixel  -- 5 pixels and a space
for i = 1, #text do
  local ch = text:sub(i, i)
  if ch ~= " " then glyphs[#glyphs + 1] = letter(ch, (i - 1) * advance) end
end
assert(#glyphs > 0, "name_tag: the text has no letters")

local text_w, text_h = #text * advance - pixel, 7 * pixel
-- The plate: the text's box plus the margin, with room for the ring hole on
-- the left.
local hole_room = hole_d + margin
local plate_w, plate_h = text_w + 2 * margin + hole_room, text_h + 2 * margin
local r = math.min(margin, plate_h / 2 - 0.1)
local plate2 = square{size = {plate_w - 2 * r, plate_h - 2 * r}}:translate(r, r, 0):offset{r = r, fn = 32}
plate2 = plate2 - circle{d = hole_d, fn = 32, center = {margin / 2 + hole_d / 2 + 1, plate_h / 2}}

local letters = union(glyphs):translate(hole_room + margin, margin, 0)
-- The letters start inside the plate (no coplanar faces to join).
return plate2:linear_extrude{height = plate_t} +
       letters:linear_extrude{height = raise + plate_t / 2}:translate(0, 0, plate_t / 2)
