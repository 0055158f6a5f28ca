// The shape tree's nodes (private to the kernel). A node describes geometry
// in its own frame; the Shape holding it adds the record.
#pragma once

#include <string>

#include <versor/error.h>
#include <versor/geometry.h>
#include <versor/shape.h>

namespace versor {

class Node {
 public:
  virtual ~Node() = default;
  virtual Dim dim() const = 0;
  virtual std::string kind() const = 0;
  virtual Mesh mesh() const {
    fail(ErrorCode::InvalidArgument, kind() + " is 2D and has no solid");
  }
  virtual Polygon2 polygon() const { fail(ErrorCode::InvalidArgument, kind() + " is 3D, not 2D"); }
};

class CubeNode final : public Node {
 public:
  CubeNode(Vec3 size, bool center);
  Dim dim() const override { return Dim::Three; }
  std::string kind() const override;
  Mesh mesh() const override { return cube_mesh(size_, center_); }

 private:
  Vec3 size_;
  bool center_;
};

class CircleNode final : public Node {
 public:
  CircleNode(double r, int segments);
  Dim dim() const override { return Dim::Two; }
  std::string kind() const override;
  Polygon2 polygon() const override { return circle_polygon(r_, segments_); }

 private:
  double r_;
  int segments_;
};

class LinearExtrudeNode final : public Node {
 public:
  LinearExtrudeNode(Shape child, const LinearExtrude& options);
  Dim dim() const override { return Dim::Three; }
  std::string kind() const override;
  Mesh mesh() const override;

 private:
  Shape child_;
  LinearExtrude options_;
};

// A general affine map the child's record could not hold.
class MatrixNode final : public Node {
 public:
  MatrixNode(Shape child, const Mat4& m) : child_(std::move(child)), m_(m) {}
  Dim dim() const override { return child_.dim(); }
  std::string kind() const override { return "matrix of (" + child_.describe() + ")"; }
  Mesh mesh() const override;
  Polygon2 polygon() const override;

 private:
  Shape child_;
  Mat4 m_;
};

}  // namespace versor
