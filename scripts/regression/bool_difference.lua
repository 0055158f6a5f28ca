-- a - b: a through hole makes genus 1. (The boolean engine snaps the
-- cylinder's corners to a grid of 2^-30 of the model's extent, so the
-- closed form holds to about 1e-9 of the volume.)
local d = cube(10) - cylinder{h = 20, r = 3, fn = 24}:translate(5, 5, -5)
expect(d):genus(1):volume(1000 - 0.5 * 24 * 9 * math.sin(2 * math.pi / 24) * 10, 1e-6)
return d
