#pragma once
// Checks done before handing a path to rosbag, so the user gets a message that says what is
// wrong ("no such file", "is a directory", "not a ROS1 bag") instead of rosbag's.
#include <string>

namespace rosbag {
class Bag;
}

namespace liosam::io {

/// Throws BagError when `path` does not name a readable ROS1 (v2.0) bag file.
void checkBagFile(const std::string& path);

/// Opens `bag` for reading; rosbag's errors become BagError naming `path`.
void openBagForReading(rosbag::Bag& bag, const std::string& path);

}  // namespace liosam::io
