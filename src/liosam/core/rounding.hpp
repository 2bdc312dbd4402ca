#pragma once
// Exact replacements for std::floor and std::llround on the per-point hot paths. Built for
// baseline x86-64 (no SSE4.1), those are a libm call or a long mask sequence each; these are
// a truncating conversion and a compare. Both are exact (the same integer as the standard
// function) for |v| < 2^52, where v - trunc(v) is computed without rounding; callers keep
// their values far inside that (coordinates in leaves or in fixed point, azimuth columns).
#include <cstdint>

namespace liosam {

/// floor(v) as an integer, for finite |v| < 2^52.
inline std::int64_t floorToInt64(double v) {
  const auto t = static_cast<std::int64_t>(v);  // towards zero
  return t - (v < static_cast<double>(t) ? 1 : 0);
}

/// std::llround(v): to the nearest integer, halves away from zero; for finite |v| < 2^52.
inline std::int64_t roundHalfAwayFromZero(double v) {
  const auto t = static_cast<std::int64_t>(v);
  const double fraction = v - static_cast<double>(t);  // exact, same sign as v
  return t + (fraction >= 0.5 ? 1 : 0) - (fraction <= -0.5 ? 1 : 0);
}

}  // namespace liosam
