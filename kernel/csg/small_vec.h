// A vector of trivially copyable values that keeps its first N in place.
//
// The plane engine keeps a winding list (operand, winding number) for every
// cell of every split face; nearly all of them hold one to three entries, and
// a std::vector for each made the engine spend a fifth of its time in the
// allocator (heaptrack on bench/models/sphere_grid.lua: 1.1 million
// allocations for windings and covers).
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>

namespace versor::plane {

template <class T, std::uint32_t N>
class SmallVec {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  using value_type = T;
  using iterator = T*;
  using const_iterator = const T*;

  SmallVec() = default;
  SmallVec(const SmallVec& o) { assign(o.data(), o.size_); }
  SmallVec(SmallVec&& o) noexcept { take(o); }
  SmallVec& operator=(const SmallVec& o) {
    if (this != &o) {
      size_ = 0;
      assign(o.data(), o.size_);
    }
    return *this;
  }
  SmallVec& operator=(SmallVec&& o) noexcept {
    if (this != &o) {
      release();
      take(o);
    }
    return *this;
  }
  ~SmallVec() { release(); }

  T* data() { return cap_ > N ? heap_ : local_; }
  const T* data() const { return cap_ > N ? heap_ : local_; }
  T* begin() { return data(); }
  T* end() { return data() + size_; }
  const T* begin() const { return data(); }
  const T* end() const { return data() + size_; }
  std::uint32_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](std::uint32_t i) { return data()[i]; }
  const T& operator[](std::uint32_t i) const { return data()[i]; }
  T& back() { return data()[size_ - 1]; }
  void clear() { size_ = 0; }
  void assign(std::uint32_t n, const T& v) {
    if (n > cap_) {
      size_ = 0;
      grow(n);
    }
    T* d = data();
    for (std::uint32_t i = 0; i < n; ++i) d[i] = v;
    size_ = n;
  }
  void reserve(std::uint32_t n) {
    if (n > cap_) grow(n);
  }

  void push_back(const T& v) {
    if (size_ == cap_) grow(size_ + 1);
    data()[size_++] = v;
  }
  T* insert(T* at, const T& v) {
    const std::uint32_t i = static_cast<std::uint32_t>(at - data());
    if (size_ == cap_) grow(size_ + 1);
    T* d = data();
    std::memmove(static_cast<void*>(d + i + 1), d + i, (size_ - i) * sizeof(T));
    d[i] = v;
    ++size_;
    return d + i;
  }
  T* erase(T* at) {
    T* d = data();
    const std::uint32_t i = static_cast<std::uint32_t>(at - d);
    std::memmove(static_cast<void*>(d + i), d + i + 1, (size_ - i - 1) * sizeof(T));
    --size_;
    return d + i;
  }

 private:
  void assign(const T* p, std::uint32_t n) {
    if (n > cap_) grow(n);
    if (n) std::memcpy(static_cast<void*>(data()), p, n * sizeof(T));
    size_ = n;
  }
  void grow(std::uint32_t need) {
    std::uint32_t cap = cap_ * 2;
    if (cap < need) cap = need;
    T* p = static_cast<T*>(std::malloc(cap * sizeof(T)));
    if (!p) throw std::bad_alloc();
    if (size_) std::memcpy(static_cast<void*>(p), data(), size_ * sizeof(T));
    release();
    heap_ = p;
    cap_ = cap;
  }
  void release() {
    if (cap_ > N) std::free(heap_);
    cap_ = N;
  }
  void take(SmallVec& o) {
    size_ = o.size_;
    cap_ = o.cap_;
    if (o.cap_ > N)
      heap_ = o.heap_;
    else
      std::memcpy(static_cast<void*>(local_), o.local_, o.size_ * sizeof(T));
    o.size_ = 0;
    o.cap_ = N;
  }

  std::uint32_t size_ = 0, cap_ = N;
  union {
    T local_[N];
    T* heap_;
  };
};

}  // namespace versor::plane
