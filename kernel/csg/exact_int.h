// Fixed-width signed integers for the exact predicates of the plane-based
// boolean engine (private to the kernel).
//
// Int<N> is an N-limb (64-bit limbs, little-endian) two's-complement integer
// on the stack: no heap, no gcd, no normalisation. Sums and products are
// exact as long as the true result fits N limbs; nothing checks that at run
// time. Every caller states the bound of what it computes (see
// plane_geom.h), and the widths are chosen from those bounds.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace versor::exact {

// (__extension__: GCC and Clang have 128-bit integers; -Wpedantic knows ISO C++ does not.)
__extension__ typedef __int128 i128;
__extension__ typedef unsigned __int128 u128;

template <int N>
struct Int {
  static_assert(N >= 1);
  std::array<std::uint64_t, N> limb{};

  constexpr Int() = default;
  constexpr Int(std::int64_t v) {  // NOLINT: implicit, as for built-in integers
    limb[0] = static_cast<std::uint64_t>(v);
    const std::uint64_t fill = v < 0 ? ~std::uint64_t{0} : 0;
    for (int i = 1; i < N; ++i) limb[i] = fill;
  }
  static constexpr Int from(i128 v) {
    Int r;
    const auto u = static_cast<u128>(v);
    r.limb[0] = static_cast<std::uint64_t>(u);
    if constexpr (N > 1) r.limb[1] = static_cast<std::uint64_t>(u >> 64);
    const std::uint64_t fill = v < 0 ? ~std::uint64_t{0} : 0;
    for (int i = 2; i < N; ++i) r.limb[i] = fill;
    return r;
  }
  // The same value in M limbs (M >= N: sign-extended; M < N: truncated).
  template <int M>
  constexpr Int<M> as() const {
    Int<M> r;
    const std::uint64_t fill = negative() ? ~std::uint64_t{0} : 0;
    for (int i = 0; i < M; ++i) r.limb[i] = i < N ? limb[i] : fill;
    return r;
  }

  constexpr bool negative() const { return (limb[N - 1] >> 63) != 0; }
  constexpr bool zero() const {
    for (std::uint64_t l : limb)
      if (l) return false;
    return true;
  }
  constexpr int sign() const { return negative() ? -1 : zero() ? 0 : 1; }

  constexpr Int operator-() const {
    Int r;
    std::uint64_t carry = 1;
    for (int i = 0; i < N; ++i) {
      const std::uint64_t v = ~limb[i] + carry;
      carry = carry && v == 0;
      r.limb[i] = v;
    }
    return r;
  }
  friend constexpr Int operator+(const Int& a, const Int& b) {
    Int r;
    std::uint64_t carry = 0;
    for (int i = 0; i < N; ++i) {
      const u128 s = static_cast<u128>(a.limb[i]) + b.limb[i] + carry;
      r.limb[i] = static_cast<std::uint64_t>(s);
      carry = static_cast<std::uint64_t>(s >> 64);
    }
    return r;
  }
  friend constexpr Int operator-(const Int& a, const Int& b) { return a + -b; }
  Int& operator+=(const Int& b) { return *this = *this + b; }
  Int& operator-=(const Int& b) { return *this = *this - b; }
  friend constexpr bool operator==(const Int&, const Int&) = default;

  // Compares as signed integers.
  friend constexpr int compare(const Int& a, const Int& b) { return (a - b).sign(); }

  // An approximation with relative error below 2^-52 (0 exactly for 0).
  double to_double() const {
    const bool neg = negative();
    const Int m = neg ? -*this : *this;  // the most negative value never occurs here
    int top = N - 1;
    while (top > 0 && m.limb[top] == 0) --top;
    double v;
    if (top == 0) {
      v = static_cast<double>(m.limb[0]);
    } else {
      // The top two limbs hold at least 65 significant bits; the rest
      // changes the value by less than 2^-64 of it.
      // (Scaled by a power of two, exactly as ldexp would, without the call:
      // every point the engine makes converts four of these.)
      constexpr double kScale[] = {1.0,     0x1p64,  0x1p128, 0x1p192, 0x1p256,
                                   0x1p320, 0x1p384, 0x1p448, 0x1p512, 0x1p576,
                                   0x1p640, 0x1p704, 0x1p768, 0x1p832, 0x1p896};
      static_assert(N <= 16);
      const u128 hi = (static_cast<u128>(m.limb[top]) << 64) | m.limb[top - 1];
      v = static_cast<double>(hi) * kScale[top - 1];
    }
    return neg ? -v : v;
  }
};

// Magnitude product of the low limbs: |a|·|b| truncated to R limbs.
template <int R, int A, int B>
constexpr Int<R> mul(const Int<A>& a, const Int<B>& b) {
  const bool na = a.negative(), nb = b.negative();
  const Int<A> x = na ? -a : a;
  const Int<B> y = nb ? -b : b;
  Int<R> r;
  for (int i = 0; i < A && i < R; ++i) {
    if (x.limb[i] == 0) continue;
    std::uint64_t carry = 0;
    for (int j = 0; j < B && i + j < R; ++j) {
      const u128 p = static_cast<u128>(x.limb[i]) * y.limb[j] + r.limb[i + j] + carry;
      r.limb[i + j] = static_cast<std::uint64_t>(p);
      carry = static_cast<std::uint64_t>(p >> 64);
    }
    if (i + B < R) {
      // propagate the last carry
      for (int k = i + B; k < R && carry; ++k) {
        const u128 s = static_cast<u128>(r.limb[k]) + carry;
        r.limb[k] = static_cast<std::uint64_t>(s);
        carry = static_cast<std::uint64_t>(s >> 64);
      }
    }
  }
  return na != nb ? -r : r;
}

// a · k for a >= 0 and any 64-bit k, exactly when |a · k| < 2^(64 N - 1):
// one pass of unsigned products where mul<>() negates and loops.
template <int N>
constexpr Int<N> mul_small(const Int<N>& a, std::int64_t k) {
  const std::uint64_t m = k < 0 ? 0 - static_cast<std::uint64_t>(k) : static_cast<std::uint64_t>(k);
  Int<N> r;
  u128 carry = 0;
  for (int i = 0; i < N; ++i) {
    const u128 p = static_cast<u128>(m) * a.limb[i] + carry;
    r.limb[i] = static_cast<std::uint64_t>(p);
    carry = p >> 64;
  }
  return k < 0 ? -r : r;
}

template <int N>
constexpr Int<N> shifted_left(const Int<N>& a, int bits) {  // a · 2^bits, bits >= 0
  Int<N> r;
  const int whole = bits / 64, part = bits % 64;
  for (int i = N - 1; i >= 0; --i) {
    const int src = i - whole;
    std::uint64_t v = 0;
    if (src >= 0) {
      v = a.limb[src] << part;
      if (part && src > 0) v |= a.limb[src - 1] >> (64 - part);
    }
    r.limb[i] = v;
  }
  return r;
}

template <int N>
constexpr Int<N> wide(i128 v) {
  return Int<N>::from(v);
}

}  // namespace versor::exact
