// Nesting levels of the faces of a constrained triangulation (private; for
// the CGAL translation units). Rings of constrained edges bound a region:
// a face is inside when it lies within an odd number of rings.
#pragma once

#include <cstddef>
#include <deque>

#include <versor/budget.h>

namespace versor::cgal {

// Flood-fills face->info().nesting (which must start at -1) from the
// infinite face, crossing one ring (a constrained edge) per level; checks
// the budget every 4,096 faces.
template <class Cdt>
void mark_nesting(Cdt& cdt, const Budget& budget = {}) {
  std::deque<typename Cdt::Edge> border;
  std::size_t faces = 0;
  auto fill = [&](typename Cdt::Face_handle start, int level) {
    if (start->info().nesting != -1) return;
    std::deque<typename Cdt::Face_handle> queue{start};
    start->info().nesting = level;
    while (!queue.empty()) {
      if ((++faces & 4095) == 0) budget.check();
      const typename Cdt::Face_handle f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const typename Cdt::Face_handle g = f->neighbor(i);
        if (g->info().nesting != -1) continue;
        if (cdt.is_constrained(typename Cdt::Edge(f, i))) {
          border.emplace_back(f, i);
        } else {
          g->info().nesting = level;
          queue.push_back(g);
        }
      }
    }
  };
  fill(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const typename Cdt::Edge e = border.front();
    border.pop_front();
    const typename Cdt::Face_handle g = e.first->neighbor(e.second);
    if (g->info().nesting == -1) fill(g, e.first->info().nesting + 1);
  }
}

}  // namespace versor::cgal
