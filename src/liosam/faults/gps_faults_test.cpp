// GPS faults (rewritten by the fault functions of `liosam inject-fault`) through
// graph::GpsConverter, the door every fix takes into the graph, and through graph::GlobalGraph
// for the faults only the graph's estimate can catch: a walk at 1.4 m/s east with exact fixes
// reporting a 1 m sigma, interpolated at 10 Hz (converter) or 2 Hz keyframe times (graph).
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "liosam/faults/fault.hpp"
#include "liosam/graph/global_graph.hpp"
#include "liosam/graph/gps_converter.hpp"

namespace liosam::faults {
namespace {

constexpr double kStart = 1000.0, kLat = 45.0, kLon = 9.0, kSpeed = 1.4;

double trueEast(double t) { return kSpeed * (t - kStart); }

/// WGS84 metres per degree of longitude at kLat (prime-vertical radius times cos(lat)).
double metresPerDegreeEast() {
  const double a = 6378137.0, e2 = 6.69437999014e-3, phi = kLat * M_PI / 180.0;
  return a / std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi)) * std::cos(phi) * M_PI / 180.0;
}

GpsFix fixAt(double t) {
  GpsFix f;
  f.t = t;
  f.value = Vec3(kLat, kLon + trueEast(t) / metresPerDegreeEast(), 100.0);
  f.covariance = Mat3::Identity();
  return f;
}

struct Outcome {
  graph::GpsConverter converter;
  std::size_t interpolated = 0;
  double worst_error = 0.0;  // m, of the interpolated positions (east, relative to the first)
  double worst_up = 0.0;     // m
};

/// 20 s of fixes at `rate` Hz through `fault`, then interpolated every 0.1 s.
Outcome run(const std::string& fault_text, double rate) {
  Outcome o;
  Fault fault = makeFault(fault_text, kStart);
  for (int i = 0; i <= static_cast<int>(20 * rate); ++i) {
    const double t = kStart + i / rate;
    for (const Record& r : fault(Record{io::SensorMessage{"gps/fix", fixAt(t)}, t}).records)
      o.converter.add(std::get<GpsFix>(r.message.data));
  }
  for (double t = kStart; t <= kStart + 20.0; t += 0.1) {
    if (const auto fix = o.converter.interpolate(t)) {
      ++o.interpolated;
      o.worst_error = std::max(o.worst_error, std::abs(fix->p_enu.x() - trueEast(t)));
      o.worst_up = std::max(o.worst_up, std::abs(fix->p_enu.z()));
    }
  }
  return o;
}

TEST(GpsFaults, MultipathJumpOf50mIsRejectedAt2Hz) {
  const Outcome o = run("gps-jump:at=8,length=0.5,by=50", 2.0);  // one fix
  EXPECT_LT(o.worst_error, 0.01);  // the fixes are exact: nothing jumped gets through
  EXPECT_GT(o.interpolated, 150u);
}

/// The walk as keyframes every 0.5 s with exact odometry, in a map frame turned by 0.4 rad
/// and shifted from the ENU frame, fed to a GPS-only graph with 60 s of 1 Hz fixes through
/// `fault` in stream order (the fixes up to each keyframe's time, then the keyframe). The
/// odometry claims the weakest information the graph allows (0.5 m per keyframe) and the
/// spacing is 0.5 m, so that nearly every keyframe is a candidate for a GPS factor: the
/// fixes next to the fault are decided by the gate, not by the other rules.
struct GraphOutcome {
  graph::GraphCounters counters;
  double worst_factor_error = 0.0;  // m, of the fixes that became GPS factors (east, ENU)
  double worst_pose_error = 0.0;    // m, of the final keyframe poses (map frame)
};

GraphOutcome runGraph(const std::string& fault_text, bool gate) {
  const Pose T_map_enu = graph::GpsAlignment{0.4, Vec3(3.0, -2.0, 0.0)}.T_map_enu();
  graph::GlobalGraphParams params;
  params.loop_enable = false;
  params.gps_gate.enable = gate;
  params.gps.min_spacing = 0.5;
  params.gps.correlation_time = 0.0;  // exact fixes: no shared error to discount
  // The information below is meant as is (the weakest allowed), not as the real odometry's,
  // whose calibration (GlobalGraphParams::odometry_information_scale) does not apply.
  params.odometry_information_scale = 1.0;
  graph::GlobalGraph g(params);
  Fault fault = makeFault(fault_text, kStart);
  odometry::Matrix6d information = odometry::Matrix6d::Zero();
  information.diagonal() << Vec3::Constant(4.0), Vec3::Constant(1e4);
  std::vector<odometry::Keyframe> keyframes;
  std::vector<Pose> truth;
  int next_fix = 0;
  for (int k = 0; k <= 120; ++k) {
    const double t = kStart + 0.5 * k + 0.25;  // between the fixes
    for (; kStart + next_fix <= t; ++next_fix) {
      const double tf = kStart + next_fix;
      for (const Record& r : fault(Record{io::SensorMessage{"gps/fix", fixAt(tf)}, tf}).records)
        g.addGps(std::get<GpsFix>(r.message.data));
    }
    Pose T = T_map_enu;
    T.translation() = T_map_enu * Vec3(trueEast(t), 0.0, 0.0);
    odometry::Keyframe kf;
    kf.id = k;
    kf.t = t;
    kf.T_world_imu = kf.T_world_lidar = T;
    kf.information = k == 0 ? odometry::Matrix6d::Zero() : information;
    keyframes.push_back(kf);
    truth.push_back(T);
    if (g.update(keyframes))
      for (std::size_t i = 0; i < keyframes.size(); ++i)
        keyframes[i].T_world_imu = keyframes[i].T_world_lidar = g.poses()[i];
  }
  GraphOutcome o;
  o.counters = g.counters();
  for (const graph::GpsMeasurement& m : g.poseGraph().gpsMeasurements()) {
    const double t = kStart + 0.5 * m.node + 0.25;
    o.worst_factor_error = std::max(o.worst_factor_error, std::abs(m.p_enu.x() - trueEast(t)));
  }
  for (std::size_t i = 0; i < truth.size(); ++i)
    o.worst_pose_error = std::max(
        o.worst_pose_error, (g.poses()[i].translation() - truth[i].translation()).norm());
  return o;
}

TEST(GpsFaults, MultipathJumpOf50mIsRejectedAt1Hz) {
  // At 1 Hz the jump between fixes (50 m in 1 s) is within the converter's max_speed
  // (50 m/s) + 5 sigma; the graph's innovation gate rejects the keyframes next to it.
  const GraphOutcome o = runGraph("gps-jump:at=40,length=1,by=50", true);
  EXPECT_GE(o.counters.gps[graph::GpsRejection::Innovation], 2u);  // the 2 s around the jump
  EXPECT_GT(o.counters.gps.added, 10u);
  EXPECT_LT(o.worst_factor_error, 0.01);  // no factor saw any part of the jump
  EXPECT_LT(o.worst_pose_error, 0.05);
  const GraphOutcome open = runGraph("gps-jump:at=40,length=1,by=50", false);
  EXPECT_GT(open.worst_factor_error, 10.0);  // what the gate keeps out
}

TEST(GpsFaults, GateKeepsEveryGoodFix) {
  const GraphOutcome gated = runGraph("gps-jump:at=40,length=0,by=50", true);  // no fault
  const GraphOutcome open = runGraph("gps-jump:at=40,length=0,by=50", false);
  EXPECT_EQ(gated.counters.gps[graph::GpsRejection::Innovation], 0u);
  EXPECT_EQ(gated.counters.gps.added, open.counters.gps.added);
}

TEST(GpsFaults, NoFixStatusIsRejectedAndLeavesAHole) {
  const Outcome o = run("gps-nofix:at=8,length=3", 2.0);
  EXPECT_EQ(o.converter.counters()[graph::GpsRejection::NoFix], 6u);
  EXPECT_LT(o.worst_error, 0.01);
  EXPECT_LT(o.interpolated, run("gps-nofix:at=8,length=0", 2.0).interpolated);
}

TEST(GpsFaults, ZeroCovarianceIsTreatedAsUnknown) {
  const Outcome o = run("gps-zero-cov", 2.0);
  EXPECT_EQ(o.converter.counters().accepted, 41u);
  ASSERT_TRUE(o.converter.interpolate(kStart + 5.0));
  const Mat3 c = o.converter.interpolate(kStart + 5.0)->covariance;
  EXPECT_GE(c.diagonal().minCoeff(), o.converter.params().cov_threshold);  // never certain
}

TEST(GpsFaults, AltitudeDatumOffsetCancelsInTheLocalFrame) {
  const Outcome o = run("gps-altitude:by=30", 2.0);  // every fix 30 m higher
  EXPECT_LT(o.worst_up, 1e-3);  // ENU is anchored at the first fix: a constant offset vanishes
  EXPECT_LT(o.worst_error, 0.01);
}

}  // namespace
}  // namespace liosam::faults
