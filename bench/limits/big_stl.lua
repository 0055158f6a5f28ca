-- The file import_stl.lua reads: a sphere of 1,959,996 triangles (98 MB of
-- binary STL); bench/limits.sh writes it once, before that case.
return sphere{r = 10, fn = 1400}
