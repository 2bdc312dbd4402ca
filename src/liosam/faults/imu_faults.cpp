#include "liosam/faults/imu_faults.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace liosam::faults {
namespace {

ImuSample* imuOf(Record& r) { return std::get_if<ImuSample>(&r.message.data); }

bool isTopic(const Record& r, const std::string& which) {
  if (which == "all") return true;
  if (which == "imu") return std::holds_alternative<ImuSample>(r.message.data);
  if (which == "lidar") return std::holds_alternative<LidarScan>(r.message.data);
  return std::holds_alternative<GpsFix>(r.message.data);  // "gps"
}

}  // namespace

Fault imuGap(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length"});
  const Window w = windowOf(spec, bag_start, 5.0, 0.5);
  return [w](Record r) {
    if (imuOf(r) != nullptr && w.contains(r.message.stamp())) return dropped();
    return unchanged(std::move(r));
  };
}

Fault imuDuplicate(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length"});
  const Window w = windowOf(spec, bag_start, 5.0, 0.1);
  return [w](Record r) {
    if (imuOf(r) == nullptr || !w.contains(r.message.stamp())) return unchanged(std::move(r));
    Outcome o = changed(r);
    o.records.push_back(std::move(r));
    return o;
  };
}

Fault imuReverse(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length"});
  const Window w = windowOf(spec, bag_start, 5.0, 0.1);
  return [w](Record r) {
    if (imuOf(r) == nullptr || !w.contains(r.message.stamp())) return unchanged(std::move(r));
    r.record_time = w.begin + w.end - r.record_time;  // mirrored inside the window
    return changed(std::move(r));
  };
}

Fault imuDelay(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "length", "delay"});
  const Window w = windowOf(spec, bag_start, 5.0, 0.1);
  const double delay = spec.number("delay", 1.5);
  if (delay <= 0.0) throw std::invalid_argument("fault 'imu-delay': delay must be positive");
  return [w, delay](Record r) {
    if (imuOf(r) == nullptr || !w.contains(r.message.stamp())) return unchanged(std::move(r));
    r.record_time += delay;
    return changed(std::move(r));
  };
}

Fault gyroSaturation(const FaultSpec& spec, double) {
  spec.requireOnly({"limit"});
  const double limit = spec.number("limit", 300.0) * M_PI / 180.0;
  if (limit <= 0.0) throw std::invalid_argument("fault 'gyro-saturation': limit must be positive");
  return [limit](Record r) {
    ImuSample* s = imuOf(r);
    if (s == nullptr || s->gyro.cwiseAbs().maxCoeff() <= limit) return unchanged(std::move(r));
    s->gyro = s->gyro.cwiseMax(-limit).cwiseMin(limit);
    return changed(std::move(r));
  };
}

Fault stampJump(const FaultSpec& spec, double bag_start) {
  spec.requireOnly({"at", "by", "topic"});
  const double from = bag_start + spec.number("at", 5.0);
  const double by = spec.number("by", 0.5);
  const std::string topic = spec.word("topic", "all");
  if (topic != "all" && topic != "imu" && topic != "lidar" && topic != "gps") {
    throw std::invalid_argument("fault 'stamp-jump': topic=" + topic +
                                " is not one of imu, lidar, gps, all");
  }
  return [from, by, topic](Record r) {
    if (!isTopic(r, topic) || r.message.stamp() < from) return unchanged(std::move(r));
    r.message.setStamp(r.message.stamp() - by);
    return changed(std::move(r));
  };
}

}  // namespace liosam::faults
