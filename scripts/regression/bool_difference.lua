-- a - b: a through hole makes genus 1.
local d = cube(10) - cylinder{h = 20, r = 3, fn = 24}:translate(5, 5, -5)
expect(d):genus(1):volume(1000 - 0.5 * 24 * 9 * math.sin(2 * math.pi / 24) * 10, 1e-9)
return d
