// Shapes: immutable values, a node of the shape tree plus a transform record.
//
// Copying a Shape is cheap (shared structure). Every operation returns a new
// Shape and leaves the old one unchanged. Geometry is built lazily, when a
// mesh is asked for (eval.h).
#pragma once

#include <memory>
#include <string>

#include <versor/affine.h>
#include <versor/geometry.h>
#include <versor/transform.h>

namespace versor {

enum class Dim { Two = 2, Three = 3 };

class Node;  // model/node.h: private

class Shape {
 public:
  // @name 3D primitives
  static Shape cube(Vec3 size, bool center = false);
  // @name 2D primitives (in the z = 0 plane)
  // The circle's record starts translated to `center`, so rotate() spins it
  // about its own center, as in the origin paper.
  static Shape circle(double r, const Resolution& res = {}, Vec2 center = {});

  // @name 2D -> 3D. The 2D shape's record is applied first; the solid's own
  // record starts fresh.
  Shape linear_extrude(const LinearExtrude& options) const;

  // @name Record steps (see transform.h for the rules)
  Shape translated(Vec3 d) const;
  Shape rotated(const Quat& q) const;  // about the record's center as placed
  Shape rotated_about(const Quat& q, Vec3 pivot) const;
  Shape scaled(Vec3 k) const;  // own frame, about the center; k > 0
  Shape with_center(Vec3 c) const;
  // A world-frame step. When the record cannot hold it, the shape is wrapped
  // in a matrix node and a fresh record starts above it: nothing is lost.
  Shape then(const Step& step) const;
  // The shape under an explicit matrix or the matrix stack: its steps in order.
  Shape placed(const Affine& a) const;

  // @name Inspection
  Dim dim() const;
  const Transform& transform() const { return record_; }
  std::string kind() const;      // "cube 10×20×30", "circle r=5 fn=64", ...
  std::string describe() const;  // kind plus the record, for people
  const Node& node() const { return *node_; }

 private:
  Shape(std::shared_ptr<const Node> node, const Transform& record);
  Shape with_record(const Transform& record) const;

  std::shared_ptr<const Node> node_;
  Transform record_;
};

}  // namespace versor
