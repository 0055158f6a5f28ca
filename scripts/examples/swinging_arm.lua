-- An animation: an arm on a post swings through three keyed poses, smoothly
-- (squad rotations and Hermite motion, continuous velocity through the keys),
-- and its hand turns with it. Each frame is one run with t = i/N.
--
--   versor scripts/examples/swinging_arm.lua --frames 60 -o out/arm_%03d.stl  (after mkdir out)
--   versor scripts/examples/swinging_arm.lua -D t=0.25 -o arm.stl

local t = time()

local post = cylinder{h = 30, r = 3, fn = 32}
local function turn(z, y) return transform.new{rotate = {z = z, y = y or 0}} end
local pose = keyframes{
  {t = 0, turn(-40)},
  {t = 0.4, turn(50, -20)},   -- the arm lifts on the way round
  {t = 0.7, turn(150)},       -- each step under 180°: slerp takes the short way
  {t = 1, turn(320)},         -- -40° again: the loop closes
  smooth = true,
}
local r = pose:at(t)
local swung = cube{24, 4, 4}:translate(0, -2, -2):place(r):translate(0, 0, 30)
local hand = sphere{r = 4, fn = 24}:translate(24, 0, 0):place(r):translate(0, 0, 30)
local scene = post + swung + hand

expect(scene):manifold():genus(0)
return scene
