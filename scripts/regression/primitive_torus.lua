-- torus{R =, r =}: genus 1.
local t = torus{R = 20, r = 5, fn = 32}
expect(t):genus(1):bounds({-25, -25, -5}, {25, 25, 5}, 0.5)
return t
