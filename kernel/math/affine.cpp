#include <versor/affine.h>
#include <versor/error.h>

namespace versor {

Affine::Affine(const Step& step) : m_(step.to_matrix()), steps_{step} {}

Affine operator*(const Affine& a, const Affine& b) {
  Affine r;
  r.m_ = a.m_ * b.m_;
  if (a.steps_.size() + b.steps_.size() > Affine::kMaxSteps) {
    r.steps_ = {Step::matrix(r.m_)};
  } else {
    r.steps_.reserve(a.steps_.size() + b.steps_.size());
    r.steps_.insert(r.steps_.end(), b.steps_.begin(), b.steps_.end());
    r.steps_.insert(r.steps_.end(), a.steps_.begin(), a.steps_.end());
  }
  return r;
}

void MatrixStack::push() {
  saved_.push_back(current_);
}

void MatrixStack::pop() {
  if (saved_.empty()) fail(ErrorCode::InvalidArgument, "pop() without a matching push()");
  current_ = std::move(saved_.back());
  saved_.pop_back();
}

void MatrixStack::translate(Vec3 d) {
  multiply(Affine(Step::translate(d)));
}
void MatrixStack::rotate(const Quat& q) {
  multiply(Affine(Step::rotate(q)));
}
void MatrixStack::scale(Vec3 k) {
  multiply(Affine(Step::scale(k)));
}
void MatrixStack::multiply(const Affine& a) {
  current_ = current_ * a;
}

}  // namespace versor
