#include <random>

#include <gtest/gtest.h>

#include "liosam/core/so3.hpp"
#include "liosam/graph/global_graph.hpp"
#include "liosam/graph/test_paths.hpp"

namespace liosam::graph {
namespace {

const Pose kImuLidar = [] {
  Pose T = Pose::Identity();
  T.translation() = Vec3(0.1, 0.0, 0.3);
  return T;
}();

/// Keyframes along the drifting odometry of the 200 m square, one per second, without
/// clouds (GPS only), with a registration information of sigma 1 cm / 2 mrad, a random-walk
/// drift of that size and a systematic yaw drift of `yaw_per_metre`.
struct Stream {
  std::vector<Pose> truth = test_paths::square(50.0, 1.0);
  std::vector<odometry::Keyframe> keyframes;
  GpsAlignment enu_in_map{1.0, Vec3(20.0, -5.0, 0.0)};

  explicit Stream(double yaw_per_metre = 0.001) {
    const auto odom = test_paths::integrate(
        truth.front(), test_paths::driftingOdometry(truth, yaw_per_metre, 0.005, 0.01, 0.002, 11));
    Matrix6d info = Matrix6d::Zero();
    info.diagonal() << Vec3::Constant(1e4), Vec3::Constant(1.0 / (0.002 * 0.002));
    for (std::size_t i = 0; i < odom.size(); ++i) {
      odometry::Keyframe kf;
      kf.id = static_cast<int>(i);
      kf.t = 100.0 + static_cast<double>(i);
      kf.T_world_imu = odom[i];
      kf.T_world_lidar = odom[i] * kImuLidar;
      kf.information = i == 0 ? Matrix6d::Zero() : info;
      keyframes.push_back(kf);
    }
  }
  /// Local (ENU) fixes at 2 Hz of the true position, noise sigma 0.3 m.
  std::vector<GpsFix> fixes(std::uint64_t seed) const {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n(0.0, 0.3);
    std::vector<GpsFix> out;
    for (std::size_t i = 0; i + 1 < truth.size(); ++i)
      for (double a : {0.0, 0.5}) {
        GpsFix f;
        f.t = keyframes[i].t + a;
        f.kind = GpsFix::Kind::Local;
        const Vec3 p = (1 - a) * truth[i].translation() + a * truth[i + 1].translation();
        f.value = enu_in_map.T_map_enu().inverse() * p + test_paths::draw3(n, rng);
        f.covariance = Mat3::Identity() * 0.09;
        out.push_back(f);
      }
    return out;
  }
};

GlobalGraphParams gpsOnly() {
  GlobalGraphParams p;
  p.loop_enable = false;
  p.gps.correlation_time = 0.0;  // Stream::fixes() has independent errors
  // Stream's information is exactly its random-walk drift: no calibration of the real
  // odometry's information (GlobalGraphParams::odometry_information_scale) applies.
  p.odometry_information_scale = 1.0;
  return p;
}

/// Feeds keyframes and fixes in stream order (fixes up to each keyframe's time + 0.6 s), and
/// applies every correction as LidarInertialOdometry::correctKeyframes does: the keyframes
/// take the graph's poses and the odometry continues from the moved newest one.
void run(GlobalGraph& graph, const Stream& s, const std::vector<GpsFix>& fixes, int* corrections) {
  std::size_t next_fix = 0;
  std::vector<odometry::Keyframe> seen;
  Pose correction = Pose::Identity();
  for (const odometry::Keyframe& original : s.keyframes) {
    while (next_fix < fixes.size() && fixes[next_fix].t <= original.t + 0.6) graph.addGps(fixes[next_fix++]);
    odometry::Keyframe kf = original;
    kf.T_world_imu = correction * original.T_world_imu;
    kf.T_world_lidar = kf.T_world_imu * kImuLidar;
    seen.push_back(kf);
    if (graph.update(seen)) {
      ++*corrections;
      correction = graph.poses().back() * original.T_world_imu.inverse();
      for (std::size_t i = 0; i < seen.size(); ++i) {
        seen[i].T_world_imu = graph.poses()[i];
        seen[i].T_world_lidar = seen[i].T_world_imu * kImuLidar;
      }
    }
  }
}

/// Horizontal: GPS without elevation does not fix z.
double endError(const std::vector<Pose>& est, const std::vector<Pose>& truth) {
  return (est.back().translation() - truth.back().translation()).head<2>().norm();
}

TEST(GlobalGraph, WithoutGpsOrLoopsTheOdometryIsKept) {
  const Stream s;
  GlobalGraphParams p = gpsOnly();
  p.gps_enable = false;
  GlobalGraph graph(p);
  int corrections = 0;
  run(graph, s, s.fixes(1), &corrections);
  EXPECT_EQ(corrections, 0);
  EXPECT_EQ(graph.counters().solves, 0u);
  EXPECT_EQ(graph.counters().gps.received, 0u);
  ASSERT_EQ(graph.poses().size(), s.keyframes.size());
  for (std::size_t i = 0; i < s.keyframes.size(); ++i)
    EXPECT_LT((graph.poses()[i].translation() - s.keyframes[i].T_world_imu.translation()).norm(), 1e-9);
}

TEST(GlobalGraph, GpsRemovesTheDriftAndAlignsTheEnuFrame) {
  const Stream s;
  GlobalGraph graph(gpsOnly());
  int corrections = 0;
  run(graph, s, s.fixes(2), &corrections);
  std::vector<Pose> odom;
  for (const auto& kf : s.keyframes) odom.push_back(kf.T_world_imu);
  const double odom_error = endError(odom, s.truth);
  ASSERT_GT(odom_error, 3.0);
  // A fix is added whenever the estimate gets less certain than one fix (sigma 0.3 m), so
  // the end is about that good: 1 m is 3 sigma of the horizontal error.
  EXPECT_LT(endError(graph.poses(), s.truth), 1.0);
  EXPECT_LT(endError(graph.poses(), s.truth), 0.2 * odom_error);
  const auto alignment = graph.gpsAlignment();
  ASSERT_TRUE(alignment);
  EXPECT_NEAR(alignment->yaw, s.enu_in_map.yaw, 1.0 * M_PI / 180.0);
  const GraphCounters c = graph.counters();
  EXPECT_GT(c.gps.added, 5u);
  EXPECT_GT(corrections, 0);
  EXPECT_GT(c.gps[GpsRejection::Spacing] + c.gps[GpsRejection::EstimateConfident], 0u);
  // Every keyframe but the newest (still waiting for a later fix) was tried exactly once.
  EXPECT_EQ(c.gps.added + c.gps.rejectedTotal(), s.keyframes.size() - 1);
  // g2o export: keyframes + the ENU vertex; odometry edges + one edge per GPS factor.
  const PoseGraphExport g = graph.exportGraph();
  EXPECT_EQ(g.vertices.size(), s.keyframes.size() + 1);
  EXPECT_EQ(g.edges.size(), s.keyframes.size() - 1 + c.gps.added);
}

/// The fixes of `s` without those in [keyframe from, keyframe to).
std::vector<GpsFix> withOutage(const Stream& s, std::uint64_t seed, int from, int to) {
  std::vector<GpsFix> out;
  for (const GpsFix& f : s.fixes(seed))
    if (f.t < s.keyframes[static_cast<std::size_t>(from)].t || f.t >= s.keyframes[static_cast<std::size_t>(to)].t)
      out.push_back(f);
  return out;
}

TEST(GlobalGraph, GoodFixesAfterALongOutageWithLargeDriftAreAccepted) {
  // 120 m without fixes on an odometry drifting 1.5 mrad of yaw per metre (systematic):
  // about 7 m off when the fixes return.
  const Stream s(0.0015);
  const std::vector<GpsFix> fixes = withOutage(s, 4, 40, 160);
  GlobalGraph graph(gpsOnly());
  int corrections = 0;
  run(graph, s, fixes, &corrections);
  EXPECT_EQ(graph.counters().gps[GpsRejection::Innovation], 0u);
  EXPECT_LT(endError(graph.poses(), s.truth), 1.0);
  // The odometry's random-walk covariance alone does not cover a systematic drift: without
  // the allowance per metre travelled the same fixes are rejected.
  GlobalGraphParams params = gpsOnly();
  params.gps_gate.drift_per_metre = 0.0;
  GlobalGraph narrow(params);
  run(narrow, s, fixes, &corrections);
  EXPECT_GT(narrow.counters().gps[GpsRejection::Innovation], 0u);
}

TEST(GlobalGraph, GateReopensWhenTheEstimateDriftedBeyondTheAllowance) {
  // 3 mrad of yaw per metre over a 120 m outage: far beyond the allowance when fixes return.
  const Stream s(0.003);
  GlobalGraph graph(gpsOnly());
  int corrections = 0;
  run(graph, s, withOutage(s, 4, 20, 140), &corrections);
  std::vector<Pose> odom;
  for (const auto& kf : s.keyframes) odom.push_back(kf.T_world_imu);
  const double odom_error = endError(odom, s.truth);
  ASSERT_GT(odom_error, 15.0);
  // Measured: odometry 17.7 m off at the end; 30 fixes rejected (35 s) before the streak
  // reopened the gate, end error 1.3 m (10.9 m with the gate never reopening).
  const GpsCounters c = graph.counters().gps;
  EXPECT_GT(c[GpsRejection::Innovation], 0u);
  EXPECT_LT(c[GpsRejection::Innovation], 45u);
  EXPECT_LT(endError(graph.poses(), s.truth), 0.1 * odom_error);
  EXPECT_LT(endError(graph.poses(), s.truth), 2.5);
  // Without the reopening the estimate stays off.
  GlobalGraphParams params = gpsOnly();
  params.gps_gate.reopen_distance = 1e9;
  GlobalGraph locked(params);
  run(locked, s, withOutage(s, 4, 20, 140), &corrections);
  EXPECT_GT(endError(locked.poses(), s.truth), 2.0 * endError(graph.poses(), s.truth));
}

TEST(GlobalGraph, KeyframesWaitForTheirFixes) {
  const Stream s;
  const std::vector<GpsFix> fixes = s.fixes(3);
  GlobalGraphParams params = gpsOnly();
  params.gps.max_time_gap = 0.5;  // the counts below are for this gap
  GlobalGraph graph(params);
  std::vector<odometry::Keyframe> seen(s.keyframes.begin(), s.keyframes.begin() + 10);
  graph.update(seen);  // no fixes yet: nothing tried, the stream is not past them
  EXPECT_EQ(graph.counters().gps.rejectedTotal() + graph.counters().gps.added, 9u)
      << "keyframes more than max_time_gap behind the stream are given up";
  for (const GpsFix& f : fixes)
    if (f.t <= s.keyframes[20].t + 0.6) graph.addGps(f);
  seen.assign(s.keyframes.begin(), s.keyframes.begin() + 21);
  graph.update(seen);
  const GpsCounters c = graph.counters().gps;
  EXPECT_EQ(c[GpsRejection::NoNearbyFix], 9u);
  EXPECT_EQ(c.added + c.rejectedTotal() + graph.counters().gps_pending, 21u);
}

TEST(GlobalGraph, BadKeyframeListsThrow) {
  Stream s;
  GlobalGraph graph(gpsOnly());
  std::vector<odometry::Keyframe> kfs(s.keyframes.begin(), s.keyframes.begin() + 3);
  kfs[2].id = 7;
  EXPECT_THROW(graph.update(kfs), std::invalid_argument);
  GlobalGraph other(gpsOnly());
  kfs[2].id = 2;
  other.update(kfs);
  kfs.pop_back();
  EXPECT_THROW(other.update(kfs), std::invalid_argument);
}

}  // namespace
}  // namespace liosam::graph
