-- rotate_extrude{}: a ring from a rectangle off the axis (genus 1).
local s = square{size = {3, 5}}:translate(10, 0, 0):rotate_extrude{fn = 48}
expect(s):genus(1)
return s
