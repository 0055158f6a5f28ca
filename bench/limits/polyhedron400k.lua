-- A prism of 400,000 points: two 200,000-gons and their sides (1-based).
local n = 200000
local points, bottom, top, faces = {}, {}, {}, {}
for i = 0, n - 1 do
  local a = 2 * math.pi * i / n
  points[#points + 1] = {math.cos(a) * 10, math.sin(a) * 10, 0}
  points[#points + 1] = {math.cos(a) * 10, math.sin(a) * 10, 1}
end
for i = n - 1, 0, -1 do bottom[#bottom + 1] = 2 * i + 1 end
for i = 0, n - 1 do top[#top + 1] = 2 * i + 2 end
faces[1], faces[2] = bottom, top
for i = 0, n - 1 do
  local j = (i + 1) % n
  faces[#faces + 1] = {2 * i + 1, 2 * j + 1, 2 * j + 2, 2 * i + 2}
end
return polyhedron{points = points, faces = faces}
