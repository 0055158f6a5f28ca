-- repair_import(): an open box (one face missing) read and closed.
local box, report = repair_import("data/open_box.off")
assert(report.changed and report.holes_filled == 1, report.description)
expect(box):manifold():genus(0)
return box
