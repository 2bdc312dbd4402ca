#include "liosam/node/imu_gate.hpp"

#include <gtest/gtest.h>

namespace liosam::node {
namespace {

ImuSample at(double t) {
  ImuSample s;
  s.t = t;
  return s;
}

std::vector<double> times(std::vector<ImuSample>& samples) {
  std::vector<double> t;
  for (const auto& s : samples) t.push_back(s.t);
  samples.clear();
  return t;
}

TEST(ImuGate, ALateSweepGetsTheSamplesUpToItsStampFirst) {
  ImuGate gate(0.05, 1.0);
  std::vector<ImuSample> out;
  for (double t : {10.0, 10.02, 10.04, 10.06}) gate.push(at(t), out);
  EXPECT_TRUE(out.empty());  // no scan yet: nothing is known to be safe
  gate.beforeScan(10.02, out);  // a sweep stamped 10.02 arrives after its IMU
  EXPECT_EQ(times(out), (std::vector<double>{10.0, 10.02}));  // ties go before the scan
  gate.afterScan(10.02, out);
  EXPECT_EQ(times(out), (std::vector<double>{10.04, 10.06}));  // up to 10.02 + lead
  EXPECT_EQ(gate.held(), 0u);
  gate.push(at(10.065), out);  // within the horizon: straight through
  EXPECT_EQ(times(out), (std::vector<double>{10.065}));
  gate.push(at(10.08), out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(gate.held(), 1u);  // 10.08 waits for the next sweep
  gate.beforeScan(10.12, out);
  EXPECT_EQ(times(out), (std::vector<double>{10.08}));
}

TEST(ImuGate, ReleasesAfterMaxHoldWithoutScans) {
  ImuGate gate(0.05, 0.5);
  std::vector<ImuSample> out;
  gate.push(at(1.0), out);
  gate.push(at(1.5), out);  // exactly max_hold behind: still held
  EXPECT_TRUE(out.empty());
  gate.push(at(1.6), out);
  EXPECT_EQ(times(out), (std::vector<double>{1.0}));
  gate.releaseAll(out);
  EXPECT_EQ(times(out), (std::vector<double>{1.5, 1.6}));
  EXPECT_EQ(gate.held(), 0u);
}

TEST(ImuGate, AnOlderScanDoesNotMoveTheHorizonBack) {
  ImuGate gate(0.05, 1.0);
  std::vector<ImuSample> out;
  gate.afterScan(2.0, out);
  gate.afterScan(1.0, out);
  gate.push(at(2.04), out);
  EXPECT_EQ(times(out), (std::vector<double>{2.04}));
  gate.push(at(2.06), out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace liosam::node
