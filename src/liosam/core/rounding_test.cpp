#include "liosam/core/rounding.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace liosam {
namespace {

TEST(Rounding, MatchesTheStandardFunctionsOnEdgeCases) {
  const double below_half = std::nextafter(0.5, 0.0);  // 0.49999999999999994
  for (double v : {0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, below_half, -below_half,
                   std::nextafter(1.0, 0.0), -std::nextafter(1.0, 0.0), 1e-300, -1e-300,
                   4503599627370495.5, -4503599627370495.5, 123456789.49999999, -7.0, 7.0}) {
    EXPECT_EQ(floorToInt64(v), static_cast<std::int64_t>(std::floor(v))) << v;
    EXPECT_EQ(roundHalfAwayFromZero(v), std::llround(v)) << v;
  }
}

TEST(Rounding, MatchesTheStandardFunctionsOnRandomValues) {
  std::mt19937_64 rng(5);
  for (double scale : {1.0, 1e3, 1e6, 1e11}) {
    std::uniform_real_distribution<double> u(-scale, scale);
    for (int i = 0; i < 100000; ++i) {
      const double v = u(rng);
      ASSERT_EQ(floorToInt64(v), static_cast<std::int64_t>(std::floor(v))) << v;
      ASSERT_EQ(roundHalfAwayFromZero(v), std::llround(v)) << v;
    }
  }
  // Exact halves and integers, where the two rules differ from other roundings.
  for (int i = -2000; i <= 2000; ++i) {
    const double v = 0.5 * i;
    ASSERT_EQ(floorToInt64(v), static_cast<std::int64_t>(std::floor(v))) << v;
    ASSERT_EQ(roundHalfAwayFromZero(v), std::llround(v)) << v;
  }
}

}  // namespace
}  // namespace liosam
