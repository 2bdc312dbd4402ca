#include "liosam/io/ros_time.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace liosam::io {

ros::Time toRosTime(double t) {
  constexpr double kMaxSeconds = 4294967295.0;  // uint32 seconds
  if (!std::isfinite(t) || t < 0.0 || t >= kMaxSeconds) {
    throw std::out_of_range("time " + std::to_string(t) + " s cannot be stored as a ROS1 stamp");
  }
  const double whole = std::floor(t);
  auto sec = static_cast<std::uint32_t>(whole);
  auto nsec = static_cast<std::int64_t>(std::llround((t - whole) * 1e9));
  if (nsec >= 1000000000) {  // rounding carried into the next second
    nsec -= 1000000000;
    sec += 1;
  }
  return ros::Time(sec, static_cast<std::uint32_t>(nsec));
}

}  // namespace liosam::io
