#include "liosam/eval/evaluate.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "liosam/eval/association.hpp"

namespace liosam::eval {
namespace {

constexpr double kPi = 3.141592653589793;

Pose makePose(double yaw, const Vec3& t) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  T.translation() = t;
  return T;
}

// A 3-D curve with turning heading: enough structure for a unique alignment.
Trajectory curve(int n, double dt) {
  Trajectory tr;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    tr.push_back({t, makePose(0.1 * t, Vec3(10 * std::cos(0.1 * t), 10 * std::sin(0.2 * t), 0.5 * std::sin(0.3 * t)))});
  }
  return tr;
}

TEST(Evaluate, IdenticalTrajectoriesHaveZeroError) {
  const Trajectory gt = curve(300, 0.1);
  const Result r = evaluate(gt, gt);
  EXPECT_EQ(r.matched, 300u);
  EXPECT_NEAR(r.ate_translation.rmse, 0.0, 1e-9);
  EXPECT_NEAR(r.ate_rotation.max, 0.0, 1e-6);
  EXPECT_NEAR(r.end_to_end, 0.0, 1e-9);
  EXPECT_NEAR(r.rpe_delta_translation.max, 0.0, 1e-9);
  EXPECT_NEAR(r.duration, 29.9, 1e-9);
}

TEST(Evaluate, ConstantOffsetWithoutAlignmentIsTheOffset) {
  const Trajectory gt = curve(200, 0.1);
  Trajectory est = gt;
  for (auto& p : est) p.pose.translation() += Vec3(1.0, 2.0, 2.0);  // |offset| = 3
  Options o;
  o.alignment = Alignment::None;
  const Result none = evaluate(gt, est, o);
  EXPECT_NEAR(none.ate_translation.rmse, 3.0, 1e-12);
  EXPECT_NEAR(none.ate_translation.max, 3.0, 1e-12);
  EXPECT_NEAR(none.ate_translation.std, 0.0, 1e-6);
  EXPECT_NEAR(none.end_to_end, 0.0, 1e-9);  // first poses aligned: a pure offset vanishes
  EXPECT_NEAR(none.rpe_delta_translation.max, 0.0, 1e-9);
  const Result se3 = evaluate(gt, est);
  EXPECT_NEAR(se3.ate_translation.rmse, 0.0, 1e-9);
  EXPECT_NEAR(se3.align.t.x(), -1.0, 1e-9);
}

TEST(Evaluate, YawAlignmentKeepsTheRollOfAStraightNoisyPath) {
  // A straight walk, the estimate turned by 40 deg about z and shifted, with centimetre
  // position noise: SE(3) may roll the estimate about the line; yaw alignment cannot.
  Trajectory gt, est;
  const Pose moved = Pose(Eigen::Translation3d(3, -2, 0.5) * Eigen::AngleAxisd(0.7, Vec3::UnitZ()));
  for (int i = 0; i < 200; ++i) {
    Pose T = Pose::Identity();
    T.translation() = Vec3(0.1 * i, 0.0, 0.0);
    gt.push_back({0.1 * i, T});
    Pose E = moved * T;
    E.translation() += Vec3(0.0, 0.01 * std::sin(1.3 * i), 0.01 * std::cos(0.7 * i));
    est.push_back({0.1 * i, E});
  }
  Options o;
  o.alignment = Alignment::Yaw;
  const Result yaw = evaluate(gt, est, o);
  EXPECT_LT(yaw.ate_translation.rmse, 0.011);
  EXPECT_LT(yaw.ate_rotation.max, 0.01);  // deg: only the yaw is estimated, and it is exact
  EXPECT_EQ(parseAlignment("yaw"), Alignment::Yaw);
  EXPECT_EQ(toString(Alignment::Yaw), "yaw");
}

TEST(Evaluate, RigidlyMovedEstimateAlignsToZeroAndRecoversTheMotion) {
  const Trajectory gt = curve(250, 0.1);
  const Pose M = makePose(30.0 * kPi / 180.0, Vec3(5.0, -3.0, 1.0));
  Trajectory est = gt;
  for (auto& p : est) p.pose = M * p.pose;
  const Result r = evaluate(gt, est);
  EXPECT_NEAR(r.ate_translation.rmse, 0.0, 1e-8);
  EXPECT_NEAR(r.ate_rotation.max, 0.0, 1e-6);
  EXPECT_TRUE(r.align.R.isApprox(M.linear().transpose(), 1e-9));
  Options o;
  o.alignment = Alignment::None;
  const Result raw = evaluate(gt, est, o);
  EXPECT_NEAR(raw.ate_rotation.rmse, 30.0, 1e-9);  // every pose turned by 30 deg
  EXPECT_NEAR(raw.end_to_end, 0.0, 1e-8);          // rigid motion: no end-to-end error
}

TEST(Evaluate, Sim3RecoversScale) {
  const Trajectory gt = curve(250, 0.1);
  Trajectory est = gt;
  for (auto& p : est) p.pose.translation() = 0.5 * p.pose.translation() + Vec3(1, 1, 1);
  Options o;
  o.alignment = Alignment::Sim3;
  const Result r = evaluate(gt, est, o);
  EXPECT_NEAR(r.align.scale, 2.0, 1e-9);
  EXPECT_NEAR(r.ate_translation.rmse, 0.0, 1e-8);
  const Result se3 = evaluate(gt, est);
  EXPECT_GT(se3.ate_translation.rmse, 1.0);
}

// Straight line at 1 m/s for 250 s; the estimate travels 1 % too far.
TEST(Evaluate, ScaleDriftGivesExactSegmentAndEndToEndErrors) {
  Trajectory gt, est;
  for (int i = 0; i <= 2500; ++i) {
    const double t = 0.1 * i;
    gt.push_back({t, makePose(0.0, Vec3(t, 0.0, 0.0))});
    est.push_back({t, makePose(0.0, Vec3(1.01 * t, 0.0, 0.0))});
  }
  Options o;
  o.alignment = Alignment::None;
  const Result r = evaluate(gt, est, o);
  EXPECT_NEAR(r.path_length, 250.0, 1e-9);
  EXPECT_NEAR(r.end_to_end, 2.5, 1e-9);
  EXPECT_NEAR(r.drift_percent, 1.0, 1e-9);
  ASSERT_EQ(r.segments.size(), 2u);  // 100 m and 200 m fit in 250 m
  EXPECT_NEAR(r.segments[0].length, 100.0, 0.0);
  EXPECT_NEAR(r.segments[0].translation_percent, 1.0, 1e-6);
  EXPECT_NEAR(r.segments[1].translation_percent, 1.0, 1e-6);
  EXPECT_EQ(r.segments[0].count, 151u);  // starts every metre from 0 to 150
  EXPECT_NEAR(r.rpe_translation_percent, 1.0, 1e-6);
  EXPECT_NEAR(r.rpe_rotation_deg_per_m, 0.0, 1e-9);
  EXPECT_NEAR(r.rpe_delta_translation.rmse, 0.01, 1e-9);  // 1 cm per second
  EXPECT_NEAR(r.ate_translation.max, 2.5, 1e-9);
}

TEST(Evaluate, HeadingDriftGivesRotationRpe) {
  // GT stands still; the estimate turns at 1 deg/s.
  Trajectory gt, est;
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.1 * i;
    gt.push_back({t, Pose::Identity()});
    est.push_back({t, makePose(t * kPi / 180.0, Vec3::Zero())});
  }
  Options o;
  o.alignment = Alignment::None;
  const Result r = evaluate(gt, est, o);
  EXPECT_NEAR(r.rpe_delta_rotation.rmse, 1.0, 1e-9);
  EXPECT_NEAR(r.rpe_delta_rotation.count, 91u, 0);
  EXPECT_NEAR(r.ate_rotation.max, 10.0, 1e-9);
  EXPECT_TRUE(r.segments.empty());
  EXPECT_EQ(r.drift_percent, 0.0);
}

TEST(Association, InterpolatesPositionLinearlyAndRotationBySlerp) {
  Trajectory gt = {{0.0, makePose(0.0, Vec3(0, 0, 0))}, {1.0, makePose(kPi / 2, Vec3(2, 4, 0))}};
  Pose p;
  ASSERT_TRUE(interpolate(gt, 0.25, 2.0, p));
  EXPECT_TRUE(p.translation().isApprox(Vec3(0.5, 1.0, 0.0), 1e-12));
  EXPECT_TRUE(p.linear().isApprox(makePose(kPi / 8, Vec3::Zero()).linear(), 1e-12));
  EXPECT_FALSE(interpolate(gt, 1.5, 2.0, p));
  EXPECT_FALSE(interpolate(gt, 0.5, 0.9, p));  // gap of 1 s > 0.9 s
  // Unsorted and non-finite inputs are handled.
  Trajectory est = {{0.75, Pose::Identity()}, {0.25, Pose::Identity()}, {std::nan(""), Pose::Identity()}};
  const auto pairs = associate(gt, est, 2.0);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].t, 0.25);
  EXPECT_TRUE(pairs[1].gt.translation().isApprox(Vec3(1.5, 3.0, 0.0), 1e-12));
}

TEST(Evaluate, EstimateBetweenGroundTruthSamplesMatchesExactly) {
  // GT at 10 Hz on a constant-rate turn; the estimate at the midpoints equals the true pose.
  Trajectory gt, est;
  for (int i = 0; i <= 100; ++i) gt.push_back({0.1 * i, makePose(0.2 * i * 0.1, Vec3(0.1 * i, 0, 0))});
  for (int i = 0; i < 100; ++i) {
    const double t = 0.1 * i + 0.05;
    est.push_back({t, makePose(0.2 * t, Vec3(t, 0, 0))});
  }
  Options o;
  o.alignment = Alignment::None;
  const Result r = evaluate(gt, est, o);
  EXPECT_EQ(r.matched, 100u);
  EXPECT_NEAR(r.ate_translation.max, 0.0, 1e-12);
  EXPECT_NEAR(r.ate_rotation.max, 0.0, 1e-6);
}

TEST(Evaluate, TooFewMatchesThrow) {
  const Trajectory gt = curve(10, 0.1);
  Trajectory est = {{100.0, Pose::Identity()}};
  EXPECT_THROW(evaluate(gt, est), std::invalid_argument);
}

TEST(ErrorStats, KnownValues) {
  const ErrorStats s = errorStats({3.0, 4.0, 0.0, 5.0});
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(50.0 / 4.0));
  EXPECT_DOUBLE_EQ(s.median, 3.5);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_NEAR(s.std, std::sqrt(12.5 - 9.0), 1e-12);
}

}  // namespace
}  // namespace liosam::eval
