#pragma once
// One decoded measurement from a bag, with the topic it came from.
#include <string>
#include <variant>

#include "liosam/core/types.hpp"

namespace liosam::io {

using SensorData = std::variant<ImuSample, LidarScan, GpsFix>;

struct SensorMessage {
  std::string topic;  // spelled as the caller requested it (with or without leading '/')
  SensorData data;

  /// The header stamp, seconds.
  double stamp() const {
    return std::visit(
        [](const auto& d) {
          using T = std::decay_t<decltype(d)>;
          if constexpr (std::is_same_v<T, LidarScan>) {
            return d.stamp;
          } else {
            return d.t;
          }
        },
        data);
  }
  /// Replaces the header stamp.
  void setStamp(double stamp) {
    std::visit(
        [&](auto& d) {
          if constexpr (std::is_same_v<std::decay_t<decltype(d)>, LidarScan>) {
            d.stamp = stamp;
          } else {
            d.t = stamp;
          }
        },
        data);
  }
};

}  // namespace liosam::io
