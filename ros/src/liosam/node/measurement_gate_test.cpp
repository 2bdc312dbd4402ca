#include "liosam/node/measurement_gate.hpp"

#include <string>

#include <gtest/gtest.h>

namespace liosam::node {
namespace {

ImuSample at(double t) {
  ImuSample s;
  s.t = t;
  return s;
}

GpsFix fixAt(double t) {
  GpsFix f;
  f.t = t;
  return f;
}

std::vector<double> times(std::vector<Measurement>& released) {
  std::vector<double> t;
  for (const auto& m : released) t.push_back(stampOf(m));
  released.clear();
  return t;
}

/// "i" for an IMU sample, "g" for a fix, in release order.
std::string kinds(std::vector<Measurement>& released) {
  std::string k;
  for (const auto& m : released) k += std::holds_alternative<GpsFix>(m) ? 'g' : 'i';
  released.clear();
  return k;
}

TEST(MeasurementGate, ALateSweepGetsTheSamplesUpToItsStampFirst) {
  MeasurementGate gate(0.05, 1.0);
  std::vector<Measurement> out;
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

TEST(MeasurementGate, ReleasesAfterMaxHoldWithoutScans) {
  MeasurementGate gate(0.05, 0.5);
  std::vector<Measurement> out;
  gate.push(at(1.0), out);
  gate.push(at(1.5), out);  // exactly max_hold behind: still held
  EXPECT_TRUE(out.empty());
  gate.push(at(1.6), out);
  EXPECT_EQ(times(out), (std::vector<double>{1.0}));
  gate.releaseAll(out);
  EXPECT_EQ(times(out), (std::vector<double>{1.5, 1.6}));
  EXPECT_EQ(gate.held(), 0u);
}

TEST(MeasurementGate, AnOlderScanDoesNotMoveTheHorizonBack) {
  MeasurementGate gate(0.05, 1.0);
  std::vector<Measurement> out;
  gate.afterScan(2.0, out);
  gate.afterScan(1.0, out);
  gate.push(at(2.04), out);
  EXPECT_EQ(times(out), (std::vector<double>{2.04}));
  gate.push(at(2.06), out);
  EXPECT_TRUE(out.empty());
}

TEST(MeasurementGate, FixesTakeTheirPlaceAmongTheImuSamplesByStamp) {
  MeasurementGate gate(0.05, 1.0);
  std::vector<Measurement> out;
  gate.push(at(5.00), out);
  gate.push(at(5.01), out);
  gate.push(at(5.02), out);
  gate.push(fixAt(5.005), out);  // a receiver slower than the IMU: arrives after 5.02
  gate.push(at(5.03), out);
  gate.push(fixAt(5.03), out);   // equal stamps keep the arrival order
  gate.beforeScan(5.1, out);
  EXPECT_EQ(kinds(out), "igiiig");
  EXPECT_EQ(gate.lateGps(), 0u);
}

TEST(MeasurementGate, AFixBehindWhatWasReleasedGoesOutAtOnceAndIsCounted) {
  MeasurementGate gate(0.05, 1.0);
  std::vector<Measurement> out;
  for (double t : {7.0, 7.02, 7.04}) gate.push(at(t), out);
  gate.beforeScan(7.0, out);
  gate.afterScan(7.0, out);
  EXPECT_EQ(times(out), (std::vector<double>{7.0, 7.02, 7.04}));
  gate.push(at(7.06), out);  // past the horizon: held
  gate.push(fixAt(7.01), out);
  EXPECT_EQ(kinds(out), "g");
  EXPECT_EQ(gate.lateGps(), 1u);
  gate.push(fixAt(7.055), out);  // not behind anything released, past the horizon: held
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(gate.lateGps(), 1u);
  gate.releaseAll(out);
  EXPECT_EQ(times(out), (std::vector<double>{7.055, 7.06}));
}

TEST(MeasurementGate, TheGpsWindowLetsAFixOvertakeTheImuSamplesJustAfterIt) {
  // rosbag play publishes a fix and the next IMU sample microseconds apart on two
  // connections; the sample may be delivered first.
  MeasurementGate gate(0.05, 1.0, 0.02);
  std::vector<Measurement> out;
  gate.afterScan(0.0, out);     // horizon 0.05
  gate.push(at(0.00003), out);  // inside the horizon, but the window holds it
  EXPECT_TRUE(out.empty());
  gate.push(fixAt(0.0), out);
  gate.push(at(0.005), out);
  EXPECT_TRUE(out.empty());
  gate.push(at(0.026), out);  // more than 0.02 newer than the first three
  EXPECT_EQ(kinds(out), "gii");
  EXPECT_EQ(gate.lateGps(), 0u);
  gate.beforeScan(0.1, out);  // a scan still takes everything up to its stamp
  EXPECT_EQ(times(out), (std::vector<double>{0.026}));
}

TEST(MeasurementGate, AFixDoesNotTriggerTheMaxHoldRelease) {
  // A fix with a stamp far ahead (a receiver with a wrong clock) must not push the IMU out
  // of order; only the IMU's own time does.
  MeasurementGate gate(0.05, 0.5);
  std::vector<Measurement> out;
  gate.push(at(3.0), out);
  gate.push(fixAt(30.0), out);
  EXPECT_TRUE(out.empty());
  gate.push(at(3.6), out);
  EXPECT_EQ(times(out), (std::vector<double>{3.0}));
}

}  // namespace
}  // namespace liosam::node
