// Uses the installed kernel as a library user would: a cube with a corner
// cut away by an exact boolean, measured, and written as binary STL.
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/shape.h>

#include <iostream>

int main(int argc, char** argv) {
  using namespace versor;
  const Shape block = Shape::cube({2, 2, 2});
  const Shape corner = Shape::cube({1, 1, 1}).translated({1, 1, 1});
  const Shape cut = Shape::boolean(BoolOp::Difference, {block, corner});
  const Mesh m = to_mesh(cut);
  std::cout << "volume " << volume(m) << ", " << (check_manifold(m).ok() ? "closed" : "open")
            << "\n";
  if (argc > 1) std::cout << export_parts(argv[1], {{"cut", cut}}, {}).summary << "\n";
  return 0;
}
