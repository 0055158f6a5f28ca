// An open-addressing hash map from 64-bit keys to 32-bit values, sized once.
//
// The engine's output stage matches edges and welds points by keys it makes
// itself (two point ids, a hashed cell); std::unordered_map allocated a node
// for each and was a third of that stage (bench/models/sphere_grid.lua).
#pragma once

#include <cstdint>
#include <vector>

namespace versor::plane {

class FlatMap {
 public:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // not a valid key

  // Room for `n` keys without growing (it never grows: n is a promise).
  explicit FlatMap(std::size_t n) {
    std::size_t cap = 16;
    while (cap < 2 * n) cap *= 2;
    keys_.assign(cap, kEmpty);
    values_.resize(cap);
    mask_ = cap - 1;
  }

  // The value of key k, or nullptr.
  const std::uint32_t* find(std::uint64_t k) const {
    for (std::size_t i = slot(k);; i = (i + 1) & mask_) {
      if (keys_[i] == k) return &values_[i];
      if (keys_[i] == kEmpty) return nullptr;
    }
  }
  std::uint32_t* find(std::uint64_t k) {
    return const_cast<std::uint32_t*>(static_cast<const FlatMap&>(*this).find(k));
  }
  // The value of key k, inserted as v when absent; `fresh` says which.
  std::uint32_t& get(std::uint64_t k, std::uint32_t v, bool& fresh) {
    for (std::size_t i = slot(k);; i = (i + 1) & mask_) {
      if (keys_[i] == k) {
        fresh = false;
        return values_[i];
      }
      if (keys_[i] == kEmpty) {
        keys_[i] = k;
        values_[i] = v;
        fresh = true;
        return values_[i];
      }
    }
  }

  // Calls f(key, value) for every entry.
  template <class F>
  void each(F&& f) const {
    for (std::size_t i = 0; i < keys_.size(); ++i)
      if (keys_[i] != kEmpty) f(keys_[i], values_[i]);
  }

 private:
  std::size_t slot(std::uint64_t k) const {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k) & mask_;
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t mask_ = 0;
};

}  // namespace versor::plane
