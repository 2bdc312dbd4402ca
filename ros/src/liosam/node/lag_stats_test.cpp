#include "liosam/node/lag_stats.hpp"

#include <gtest/gtest.h>

namespace liosam::node {
namespace {

TEST(LagStats, EmptyIsZero) {
  LagStats s;
  EXPECT_EQ(s.count(), 0u);
  EXPECT_EQ(s.mean(), 0.0);
  EXPECT_EQ(s.max(), 0.0);
  EXPECT_EQ(s.quantile(0.5), 0.0);
}

TEST(LagStats, NearestRankQuantiles) {
  LagStats s;
  for (double v : {0.5, 0.1, 0.4, 0.2, 0.3}) s.add(v);  // unordered on purpose
  EXPECT_EQ(s.count(), 5u);
  EXPECT_DOUBLE_EQ(s.mean(), 0.3);
  EXPECT_DOUBLE_EQ(s.max(), 0.5);
  EXPECT_DOUBLE_EQ(s.quantile(0.0), 0.1);
  EXPECT_DOUBLE_EQ(s.quantile(0.5), 0.3);   // rank ceil(2.5) = 3
  EXPECT_DOUBLE_EQ(s.quantile(0.95), 0.5);  // rank ceil(4.75) = 5
  EXPECT_DOUBLE_EQ(s.quantile(0.2), 0.1);   // rank 1
  EXPECT_DOUBLE_EQ(s.quantile(0.21), 0.2);  // rank 2
  const nlohmann::json j = s.toJson();
  EXPECT_EQ(j["count"], 5);
  EXPECT_DOUBLE_EQ(j["p95"].get<double>(), 0.5);
}

}  // namespace
}  // namespace liosam::node
