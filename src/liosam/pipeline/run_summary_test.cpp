#include "liosam/pipeline/run_summary.hpp"

#include <gtest/gtest.h>

namespace liosam::pipeline {
namespace {

odometry::ScanResult scan(int iterations, bool converged, long searches) {
  odometry::ScanResult r;
  r.registration.iterations = iterations;
  r.registration.converged = converged;
  r.registration.map_searches = searches;
  r.timings.total_ms = 5.0;
  return r;
}

TEST(RunStatistics, CountsTheRegistrationsIterationsSearchesAndFailuresToConverge) {
  RunStatistics stats;
  stats.add(scan(4, true, 3000));
  stats.add(scan(30, false, 9000));
  stats.add(scan(0, false, 0));  // not registered (e.g. before initialization): left out
  const nlohmann::json j = stats.toJson();
  EXPECT_EQ(j["scans"], 3);
  const nlohmann::json& reg = j["registration"];
  EXPECT_EQ(reg["not_converged"], 1);
  EXPECT_DOUBLE_EQ(reg["iterations"]["mean"].get<double>(), 17.0);
  EXPECT_DOUBLE_EQ(reg["iterations"]["max"].get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(reg["map_searches"]["mean"].get<double>(), 6000.0);
}

}  // namespace
}  // namespace liosam::pipeline
