// GPS faults on the first 30 s of the simulated drive (61 fixes at 2 Hz), end to end through
// pipeline::runBag with GPS and loops on; gps_faults_test.cpp checks the same faults part by
// part. Fault-free, the graph aligns GPS to the map and adds 6 factors: ATE 0.061 m,
// end-to-end 0.196 m. Every case must finish with finite outputs, count what the fault did
// in summary.json (graph.gps) and keep the error near the fault-free run's (bounds about 2x).
#include <gtest/gtest.h>

#include "robustness_fixture.hpp"

namespace liosam::faults::test {
namespace {

const nlohmann::json& gpsCounters(const CaseResult& r) { return r.summary["graph"]["gps"]; }
int rejected(const CaseResult& r, const char* reason) {
  return gpsCounters(r)["rejected_by_reason"][reason].get<int>();
}

void expectFinishedAndClose(const CaseResult& r) {
  EXPECT_FALSE(r.summary["interrupted"].get<bool>());
  EXPECT_EQ(nonFiniteOutput(r.out_dir), "");
  EXPECT_EQ(rejected(r, "disagrees with estimate"), 0);
  EXPECT_LT(r.error.ate_translation.rmse, 0.12);
  EXPECT_LT(r.error.end_to_end, 0.4);
}

TEST(GpsFaultRuns, MultipathJumpOf50mIsRejectedAndCounted) {
  // Measured: the 2 fixes of the jump and the 3 while it settles rejected as "jump between
  // fixes", 6 factors added, ATE and end-to-end as fault-free.
  const CaseResult r = runFault("gps_jump", "gps-jump:at=12,length=1,by=50", drive());
  expectFinishedAndClose(r);
  EXPECT_GE(rejected(r, "jump between fixes"), 2);
  EXPECT_GE(gpsCounters(r)["added"].get<int>(), 4);
}

TEST(GpsFaultRuns, NoFixStatusIsRejectedAndCounted) {
  // Measured: the 10 fixes of the 5 s rejected as "no fix", 6 factors added, as fault-free.
  const CaseResult r = runFault("gps_nofix", "gps-nofix:at=10,length=5", drive());
  expectFinishedAndClose(r);
  EXPECT_EQ(rejected(r, "no fix"), 10);
  EXPECT_GE(gpsCounters(r)["added"].get<int>(), 4);
}

TEST(GpsFaultRuns, ZeroCovarianceFixesAreUsedAtTheLowestWeight) {
  // A receiver that reports no covariance: its fixes get gpsCovThreshold (the least certain
  // accepted). Measured: all 61 accepted, 6 factors added, ATE and end-to-end as fault-free.
  // Before, the bag reader gave them 4 m^2, above the 2 m^2 gate: all 61 were rejected as
  // "covariance too large" and no factor was added.
  const CaseResult r = runFault("gps_zero_cov", "gps-zero-cov", drive());
  expectFinishedAndClose(r);
  EXPECT_EQ(rejected(r, "covariance too large"), 0);
  EXPECT_EQ(gpsCounters(r)["accepted"].get<int>(), 61);
  EXPECT_GE(gpsCounters(r)["added"].get<int>(), 4);
}

TEST(GpsFaultRuns, AltitudeDatumOffsetChangesNothing) {
  // Every fix 30 m higher: the local frame is anchored at the first fix, so the run is the
  // fault-free one (an offset of 0 m), counters and error.
  const CaseResult r = runFault("gps_altitude", "gps-altitude:by=30", drive());
  const CaseResult none = runFault("gps_altitude_0", "gps-altitude:by=0", drive());
  expectFinishedAndClose(r);
  EXPECT_EQ(gpsCounters(r), gpsCounters(none));
  EXPECT_NEAR(r.error.ate_translation.rmse, none.error.ate_translation.rmse, 1e-3);
  EXPECT_NEAR(r.error.end_to_end, none.error.end_to_end, 1e-3);
}

}  // namespace
}  // namespace liosam::faults::test
