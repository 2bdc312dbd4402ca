#include "liosam/imu/imu_buffer.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "liosam/imu/test_motion.hpp"

namespace liosam::imu {
namespace {

ImuSample at(double t, double value) {
  ImuSample s;
  s.t = t;
  s.gyro = Vec3::Constant(value);
  s.acc = Vec3::Constant(2.0 * value);
  return s;
}

TEST(ImuBuffer, RejectsAndCountsBadSamples) {
  ImuBuffer buffer;
  EXPECT_TRUE(buffer.push(at(0.000, 1.0)));
  EXPECT_TRUE(buffer.push(at(0.005, 2.0)));
  EXPECT_FALSE(buffer.push(at(0.005, 3.0)));  // duplicate
  EXPECT_FALSE(buffer.push(at(0.001, 3.0)));  // out of order
  ImuSample nan = at(0.010, 1.0);
  nan.acc.y() = std::nan("");
  EXPECT_FALSE(buffer.push(nan));
  EXPECT_TRUE(buffer.push(at(0.010, 4.0)));
  EXPECT_EQ(buffer.size(), 3u);
  EXPECT_EQ(buffer.stats().accepted, 3u);
  EXPECT_EQ(buffer.stats().duplicates, 1u);
  EXPECT_EQ(buffer.stats().out_of_order, 1u);
  EXPECT_EQ(buffer.stats().non_finite, 1u);
  EXPECT_EQ(buffer.samples()[1].gyro.x(), 2.0);
}

TEST(ImuBuffer, CountsGapsAgainstTheNominalRate) {
  ImuConfig config;
  config.rate = 200.0;
  ImuBuffer buffer(config);
  for (int i = 0; i < 10; ++i) buffer.push(at(i * 0.005, i));
  buffer.push(at(0.045 + 0.02, 0.0));  // 4 periods: a gap
  buffer.push(at(0.070, 0.0));
  EXPECT_EQ(buffer.stats().gaps, 1u);
  EXPECT_NEAR(buffer.stats().longest_gap, 0.02, 1e-12);
  EXPECT_NEAR(buffer.longestSpacing(0.0, 0.03), 0.005, 1e-12);
  EXPECT_NEAR(buffer.longestSpacing(0.05, 0.07), 0.02, 1e-12);
  EXPECT_NEAR(buffer.longestSpacing(0.047, 0.048), 0.02, 1e-12);  // inside the gap
  EXPECT_EQ(buffer.longestSpacing(0.08, 0.09), 0.0);  // after the last sample
}

TEST(ImuBuffer, AWrongConfiguredRateIsReplacedByTheMeasuredOne) {
  ImuConfig config;
  config.rate = 1000.0;  // the data come at 200 Hz: every spacing would be a "gap"
  ImuBuffer buffer(config);
  for (std::size_t i = 0; i < 2 * ImuBuffer::kRateSamples; ++i) buffer.push(at(i * 0.005, 0.0));
  EXPECT_TRUE(buffer.stats().rate_mismatch);
  EXPECT_NEAR(buffer.stats().measured_rate, 200.0, 1e-6);
  EXPECT_EQ(buffer.stats().gaps, 0u);
  buffer.push(at(0.5 + 0.1, 0.0));  // a real gap is still seen
  EXPECT_EQ(buffer.stats().gaps, 1u);

  ImuBuffer right;  // the default 200 Hz matches
  for (std::size_t i = 0; i < ImuBuffer::kRateSamples; ++i) right.push(at(i * 0.005, 0.0));
  EXPECT_FALSE(right.stats().rate_mismatch);
}

TEST(ImuBuffer, CountsClippedRunsButKeepsTheSamples) {
  ImuBuffer buffer;
  ImuSample s = at(0.0, 0.1);
  for (int i = 0; i < 10; ++i) {  // a large rate that varies: not clipped
    s.t = 0.005 * i;
    s.gyro.z() = 3.0 + 0.01 * i;
    EXPECT_TRUE(buffer.push(s));
  }
  EXPECT_EQ(buffer.stats().saturated, 0u);
  s.gyro.z() = 5.236;  // 300 deg/s held: the 3rd equal sample on is counted
  for (int i = 10; i < 15; ++i) {
    s.t = 0.005 * i;
    EXPECT_TRUE(buffer.push(s));
  }
  EXPECT_EQ(buffer.stats().saturated, 3u);
  EXPECT_EQ(buffer.size(), 15u);
  s.gyro.z() = 0.2;  // small values repeating (a still, noise-free sensor) are not clipping
  for (int i = 15; i < 20; ++i) {
    s.t = 0.005 * i;
    buffer.push(s);
  }
  EXPECT_EQ(buffer.stats().saturated, 3u);
}

TEST(ImuBuffer, BetweenInterpolatesTheEnds) {
  ImuBuffer buffer;
  for (int i = 0; i <= 10; ++i) buffer.push(at(i * 0.01, i));
  const std::vector<ImuSample> s = buffer.between(0.025, 0.0625);
  ASSERT_EQ(s.size(), 6u);  // 0.025, 0.03, 0.04, 0.05, 0.06, 0.0625
  EXPECT_DOUBLE_EQ(s.front().t, 0.025);
  EXPECT_NEAR(s.front().gyro.x(), 2.5, 1e-12);
  EXPECT_NEAR(s.front().acc.z(), 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(s[1].t, 0.03);
  EXPECT_DOUBLE_EQ(s.back().t, 0.0625);
  EXPECT_NEAR(s.back().gyro.y(), 6.25, 1e-12);
  // Beyond the buffer the nearest sample is held.
  EXPECT_NEAR(buffer.sampleAt(0.5).gyro.x(), 10.0, 1e-12);
  EXPECT_TRUE(buffer.between(0.5, 0.4).empty());
  EXPECT_THROW(ImuBuffer().sampleAt(1.0), std::out_of_range);
}

TEST(ImuBuffer, PruneKeepsTheStencilBeforeTheWindow) {
  ImuBuffer buffer;
  for (int i = 0; i <= 20; ++i) buffer.push(at(i * 0.01, i));
  buffer.pruneBefore(0.1);
  EXPECT_DOUBLE_EQ(buffer.frontTime(), 0.07);
  const std::vector<ImuSample> cover = buffer.samplesCovering(0.105, 0.13);
  EXPECT_DOUBLE_EQ(cover.front().t, 0.08);  // 3 before the first sample after 0.105
  EXPECT_DOUBLE_EQ(cover.back().t, 0.15);   // the sample at 0.13 and 2 after it
  buffer.pruneBefore(1.0);
  EXPECT_EQ(buffer.size(), 3u);
}

}  // namespace
}  // namespace liosam::imu
