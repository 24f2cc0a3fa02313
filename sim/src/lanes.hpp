#pragma once
// kLanes doubles side by side (GCC's vector extensions), for the passes that are bound by
// arithmetic. Every operation is the scalar IEEE operation lane by lane (no fused multiply-add:
// neither the x86-64 baseline nor the AVX2 clone enables FMA; no reassociation), so a lane
// gives the bits of the scalar code that it replaces, on either build of a cloned function.
// A function marked SHELLFRAG_LANE_CLONES is built for AVX2 (four lanes in one register) and
// for the baseline (two SSE2 registers), and the loader picks one for the machine.
#include <cmath>
#include <cstdint>
#include <cstring>

// -DSHELLFRAG_LANE_CLONES= (empty) builds the baseline alone, e.g. to compare its bits.
#ifndef SHELLFRAG_LANE_CLONES
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SHELLFRAG_LANE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SHELLFRAG_LANE_CLONES
#endif
#endif

// The helpers are always inlined, into whichever build calls them: their 32-byte values never
// cross a call, so the baseline's psABI note on passing them does not apply (sim/ is built
// with -Wno-psabi).
namespace shellfrag::sim::lanes {

inline constexpr int kLanes = 4;
using Lane = double __attribute__((vector_size(kLanes * sizeof(double))));
using Mask = std::int64_t __attribute__((vector_size(kLanes * sizeof(double))));  // -1 true, 0 false

// A 3-vector per lane: x, y and z of kLanes points.
struct LaneVec {
  Lane x, y, z;  // not zero-filled: the passes set every lane (a fill cost as much as their arithmetic)
  [[gnu::always_inline]] LaneVec& operator+=(const LaneVec& b) {
    x += b.x;
    y += b.y;
    z += b.z;
    return *this;
  }
  [[gnu::always_inline]] LaneVec& operator-=(const LaneVec& b) {
    x -= b.x;
    y -= b.y;
    z -= b.z;
    return *this;
  }
};
[[gnu::always_inline]] inline LaneVec operator+(const LaneVec& a, const LaneVec& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
[[gnu::always_inline]] inline LaneVec operator-(const LaneVec& a, const LaneVec& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
[[gnu::always_inline]] inline LaneVec operator-(const LaneVec& a) { return {-a.x, -a.y, -a.z}; }
[[gnu::always_inline]] inline LaneVec operator*(const LaneVec& a, Lane s) { return {a.x * s, a.y * s, a.z * s}; }
[[gnu::always_inline]] inline LaneVec operator*(Lane s, const LaneVec& a) { return {s * a.x, s * a.y, s * a.z}; }
[[gnu::always_inline]] inline Lane dot(const LaneVec& a, const LaneVec& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}  // vec3::dot's order

// 1 / sqrt(v) where v > 0, else 0 (a zero-length edge).
[[gnu::always_inline]] inline Lane inverse_sqrt(Lane v) {
  Lane root;
  for (int l = 0; l < kLanes; ++l) root[l] = std::sqrt(v[l]);  // sqrtpd (the library is built with -fno-math-errno)
  const Lane zero{}, one = zero + 1.0;
  return v > zero ? one / root : zero;
}
// std::max(0.0, v): v where 0 < v, else +0 (NaN included).
[[gnu::always_inline]] inline Lane at_least_zero(Lane v) {
  const Lane zero{};
  return zero < v ? v : zero;
}
// where m: a, else b, per component.
[[gnu::always_inline]] inline LaneVec select(Mask m, const LaneVec& a, Lane b) {
  return {m ? a.x : b, m ? a.y : b, m ? a.z : b};
}

// kLanes doubles from or to memory (any alignment), one vector load or store.
[[gnu::always_inline]] inline Lane load(const double* p) {
  Lane v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store(Lane v, double* p) { std::memcpy(p, &v, sizeof v); }
// The points p[l][0..2] of the lanes, built in registers: a lane written one at a time goes
// through memory, and the vector load after four scalar stores stalls (no store forwarding).
[[gnu::always_inline]] inline LaneVec points(const double* p0, const double* p1, const double* p2, const double* p3) {
  return {Lane{p0[0], p1[0], p2[0], p3[0]}, Lane{p0[1], p1[1], p2[1], p3[1]}, Lane{p0[2], p1[2], p2[2], p3[2]}};
}
// A mask from kLanes truths, built in registers as points() is.
[[gnu::always_inline]] inline Mask mask(bool m0, bool m1, bool m2, bool m3) {
  return Mask{-std::int64_t{m0}, -std::int64_t{m1}, -std::int64_t{m2}, -std::int64_t{m3}};
}

}  // namespace shellfrag::sim::lanes
